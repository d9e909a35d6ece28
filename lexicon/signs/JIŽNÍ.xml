<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="JIŽNÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'jižní'" hands="one" license="CC BY-SA 3.0" fsw="M518x532S30004482x483S19a10468x511S20500497x521">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neck" palm="left" fingers="up" contact="thumb"/>
  </keyframe>
</keyframes>
