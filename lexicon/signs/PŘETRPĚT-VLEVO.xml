<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘETRPĚT-VLEVO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'přetrpět_vlevo'; not played: body symbols, face symbols" hands="one" license="CC BY-SA 3.0" fsw="L522x601S36d01480x515S21100484x557S14c52481x527S20352496x586S22b04497x552S33b00478x475">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="stomach" palm="down" fingers="left" contact="thumb"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="stomach" offset="0.0 0.0 -0.09" palm="down" fingers="left" contact="thumb"/>
  </keyframe>
</keyframes>
