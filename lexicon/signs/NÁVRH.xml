<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NÁVRH" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'návrh'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M521x534S36d00479x467S1f510485x486S1f518469x517S20e00469x488S20e00488x519S22e00448x483S22e10501x516">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="0.0058 0.0 0.1051" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.0058 0.0 -0.1051" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
