<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MENSTRUACE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'menstruace B'" hands="one" license="CC BY-SA 3.0" fsw="M564x541S30004482x483S13f10535x522S12712478x518S26506516x523S20e00512x512">
  <keyframe time="350">
    <handshape hand="P" name="3"/>
    <place hand="P" location="neck" palm="left" fingers="up" contact="thumb"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="K"/>
    <place hand="P" location="neck" offset="-0.05 0.0 0.0" palm="down" fingers="left" contact="thumb"/>
  </keyframe>
</keyframes>
