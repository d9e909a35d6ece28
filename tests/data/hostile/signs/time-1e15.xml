<keyframes gloss="AHOJ">
  <keyframe time="0">
    <quat boneName="PPaze" w="0.94" x="0.34" y="0" z="0"/>
  </keyframe>
  <keyframe time="1e15">
    <angles boneName="PPredlokti" flex="90" twist="-20"/>
  </keyframe>
</keyframes>
