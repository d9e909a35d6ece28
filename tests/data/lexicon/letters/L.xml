<keyframes gloss="L" confidence="L" note="provisional">
  <keyframe time="0" hold="120">
    <handshape hand="P" name="L"/>
    <place hand="P" location="fingerspelling"/>
  </keyframe>
</keyframes>
