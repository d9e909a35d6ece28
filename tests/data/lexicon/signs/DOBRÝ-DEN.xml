<keyframes gloss="DOBRÝ-DEN">
  <keyframe time="0">
    <handshape hand="P" name="S"/>
    <place hand="P" location="chest"/>
  </keyframe>
  <keyframe time="300" hold="150">
    <handshape hand="P" name="B"/>
    <place hand="P" location="neutral"/>
  </keyframe>
</keyframes>
