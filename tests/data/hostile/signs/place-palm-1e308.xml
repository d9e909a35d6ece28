<keyframes gloss="AHOJ">
  <keyframe time="200">
    <place hand="P" location="chin" palm="1e308 -1e308 0"/>
  </keyframe>
</keyframes>
