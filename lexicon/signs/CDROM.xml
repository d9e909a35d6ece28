<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="CDROM" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'cdrom'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M517x538S15a39482x510S19a51494x511S2a400491x461">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.0176 0.0 -0.0102" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0176 0.0 0.0102" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0324 0.0 0.0348" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0324 0.0 -0.0102" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0324 0.0 -0.0552" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="0.0176 0.0 -0.0102" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
