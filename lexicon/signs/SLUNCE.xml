<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SLUNCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'Slunce A'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M556x518S34600482x483S11511521x491S22f03535x478">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" offset="-0.1671 0.0 0.3154" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1035 0.0 0.2518" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1671 0.0 0.3154" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1035 0.0 0.2518" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
