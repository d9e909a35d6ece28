<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="URAZIT-SE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'urazit_se C'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M542x573S34600482x483S1ce01509x550S14c01516x509S22a00523x537">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" offset="-0.0959 0.0 -0.0777" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.0959 0.0 -0.0277" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
