<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŠTERNBERK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'Šternberk B'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M573x519S34500482x483S1ea01520x490S21404529x514S2e500550x485">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="ear" palm="back" fingers="0.707106781187 0.0 0.707106781187" contact="fist"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.0139 -0.01 -0.0139" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="0.0111 -0.01 -0.0389" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.0139 -0.01 -0.0639" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.0389 -0.01 -0.0389" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.0139 -0.01 -0.0139" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="0.0111 -0.01 -0.0389" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.0139 -0.01 -0.0639" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="ear" offset="-0.0389 -0.01 -0.0389" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
