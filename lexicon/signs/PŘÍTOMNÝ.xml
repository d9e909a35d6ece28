<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘÍTOMNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'přítomný'" hands="one" license="CC BY-SA 3.0" fsw="M513x529S26500493x470S14c50488x498S22230487x493S22230487x489">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0 -0.05 0.0" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
