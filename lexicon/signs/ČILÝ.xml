<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČILÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'čilý A'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M556x566S33f00482x483S20331509x540S20337470x540S2e515444x539S2e50d533x539">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 0.039" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.039" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 0.039" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.039" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 -0.0318" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 -0.0318" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0722 0.0 -0.0318" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 -0.0318" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1076 0.0 0.0036" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.0722 0.0 0.0036" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
