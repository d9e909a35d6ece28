<keyframes gloss="S" confidence="L" note="provisional">
  <keyframe time="0" hold="120">
    <handshape hand="P" name="S"/>
    <place hand="P" location="fingerspelling"/>
  </keyframe>
</keyframes>
