<keyframes gloss="I" confidence="L" note="provisional">
  <keyframe time="0" hold="120">
    <handshape hand="P" name="I"/>
    <place hand="P" location="fingerspelling"/>
  </keyframe>
</keyframes>
