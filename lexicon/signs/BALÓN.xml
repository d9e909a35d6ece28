<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BALÓN" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'balón B'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M534x546S1f502490x522S15450490x478S37707466x539S22b07510x455S22b17508x509S2fb06519x487">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <place hand="P" location="neutral" offset="0.0 0.0 -0.1474" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0636 0.0 -0.0838" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="-0.1272 0.0 -0.0202" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
