<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="JAKO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'jako'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M532x540S10e31507x460S10e39467x460S10e41506x510S10e49467x510S22a04512x492S22a14473x493S2fb04492x502">
  <keyframe time="350">
    <handshape hand="P" name="V"/>
    <handshape hand="L" name="V"/>
    <place hand="P" location="neutral" offset="-0.0772 0.0 0.1694" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0739 0.0 0.1694" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0772 0.0 0.1194" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0739 0.0 0.1194" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
