<keyframes gloss="J" confidence="L" note="provisional">
  <keyframe time="0">
    <handshape hand="P" name="I"/>
    <place hand="P" location="fingerspelling"/>
  </keyframe>
  <keyframe time="250" ease="out">
    <angles boneName="PPredlokti" twist="40"/>
  </keyframe>
</keyframes>
