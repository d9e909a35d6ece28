<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="CHROMOZOM" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="M" note="SignWriting 'chromozom 2'; not played: body symbols, face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M518x588S34400482x483S10e01475x540S10e09492x540S3770b475x566S37703496x564">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="V"/>
    <handshape hand="L" name="V"/>
    <place hand="P" location="neutral" offset="0.0521 0.0 -0.0269" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0021 0.0 -0.0269" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
