<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NEDETERMINISTICKÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'nedeterministický'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M535x534S17618466x483S10050485x479S26606493x466S26606499x480S26606505x494S26605472x510S26605492x512">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="O"/>
    <place hand="P" location="neutral" offset="-0.0027 0.0 -0.0085" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0027 0.0 0.0085" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0927 0.0 -0.0085" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1827 0.0 -0.0085" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.2727 0.0 -0.0085" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.3363 0.0636 -0.0085" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.3999 0.1272 -0.0085" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
