<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VŮLE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'vůle'; written with the left hand; signed with the dominant hand, mirrored; not played: body symbols, face symbols" hands="one" license="CC BY-SA 3.0" fsw="M535x584S36d00479x524S15d1f478x529S22b05511x560S34600480x482S21100499x547">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="chest" palm="0.707106781187 0.0 0.707106781187" fingers="-0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="chest" offset="0.0636 0.0 -0.0636" palm="0.707106781187 0.0 0.707106781187" fingers="-0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
</keyframes>
