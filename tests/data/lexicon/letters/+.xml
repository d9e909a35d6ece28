<keyframes gloss="+" note="repeated letter: a small sideways bounce; fingers hold">
  <keyframe time="120">
    <place hand="P" location="fingerspelling" offset="-0.04 0 0"/>
  </keyframe>
  <keyframe time="120">
    <place hand="P" location="fingerspelling"/>
  </keyframe>
</keyframes>
