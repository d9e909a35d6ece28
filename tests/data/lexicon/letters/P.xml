<keyframes gloss="P" confidence="L" note="provisional">
  <keyframe time="0" hold="120">
    <handshape hand="P" name="B"/>
    <place hand="P" location="fingerspelling"/>
  </keyframe>
</keyframes>
