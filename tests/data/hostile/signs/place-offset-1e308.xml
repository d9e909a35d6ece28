<keyframes gloss="AHOJ">
  <keyframe time="200">
    <place hand="P" location="chin" offset="0 -1e308 0"/>
  </keyframe>
</keyframes>
