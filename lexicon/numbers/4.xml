<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="4" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '4'" hands="one" license="CC BY-SA 3.0" fsw="M514x515S14401486x486">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="4"/>
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
