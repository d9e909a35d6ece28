<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŮJČIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'půjčit'; written with the left hand; signed with the dominant hand, mirrored" hands="one" license="CC BY-SA 3.0" fsw="M516x526S1ea0f491x498S2eb32484x474">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.045 0.0 0.045" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0 0.0 0.09" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 0.045" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.045 0.0 0.045" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0 0.0 0.09" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 0.045" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
