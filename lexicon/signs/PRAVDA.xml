<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PRAVDA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'pravdaL'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="L532x534S11510489x504S20500519x507S26600516x475S32403482x483S33b00482x483">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="chin" palm="left" fingers="up" contact="fingertip"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="chin" offset="0.0 -0.108 -0.12" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
