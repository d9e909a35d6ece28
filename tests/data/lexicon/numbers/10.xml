<keyframes gloss="10" confidence="L" note="provisional">
  <keyframe time="0" hold="200">
    <handshape hand="P" name="S"/>
    <quat boneName="PPalecA" w="1" x="0" y="0" z="0"/>
    <place hand="P" location="neutral" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
