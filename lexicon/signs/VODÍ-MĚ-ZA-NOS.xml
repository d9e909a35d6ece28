<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VODÍ-MĚ-ZA-NOS" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'vodí mě za nos B'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M523x518S1a020493x465S34600482x483S20500513x477S26500494x447">
  <keyframe time="350">
    <handshape hand="P" name="I"/>
    <place hand="P" location="forehead" palm="forward" fingers="up" contact="back"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="forehead" offset="0.0 -0.065 -0.01" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
