<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZVĚTŠOVAT-SE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="L" note="SignWriting 'zvětšovat se'" hands="one" license="CC BY-SA 3.0" fsw="M526x515S1f446475x486S22106494x486S1ed46507x489">
  <keyframe time="350">
    <handshape hand="P" name="G"/>
    <place hand="P" location="neutral" offset="0.1169 0.0 0.0051" palm="forward" fingers="right"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="-0.1169 0.0 -0.0051" palm="forward" fingers="right"/>
  </keyframe>
</keyframes>
