<keyframes gloss="HLAVA" hands="one" confidence="L" note="provisional">
  <keyframe time="0">
    <handshape hand="P" name="B"/>
    <place hand="P" location="forehead" offset="0 -0.05 0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="300" hold="100">
    <angles boneName="PZapesti" flex="20"/>
  </keyframe>
</keyframes>
