<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MLUVIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'mluvit'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M560x546S34600482x483S14c52485x518S22522472x514S27100520x522">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="0.0566 0.0 0.1392" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0566 -0.09 0.1392" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0566 0.0 0.1392" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0566 -0.09 0.1392" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0566 0.0 0.1392" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0566 -0.09 0.1392" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
