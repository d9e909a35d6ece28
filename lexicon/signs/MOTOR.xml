<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MOTOR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'motor B'" hands="one" license="CC BY-SA 3.0" fsw="M522x522S10001501x492S2ea33478x479">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0 0.0 -0.0354" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0354 0.0 -0.0354" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0354 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0 0.0 -0.0354" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0354 0.0 -0.0354" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0354 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
