<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="UMÍSTIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'umístit B'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M522x552S2891a448x498S2890a485x498S15440482x517S15448440x518S36d00480x448S36d00479x548">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.0823 0.0 0.0034" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0823 0.0 -0.0034" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="227">
    <place hand="P" location="neutral" offset="-0.1273 0.0 0.0214" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0373 0.0 0.0146" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="227" hold="200">
    <place hand="P" location="neutral" offset="-0.1723 0.0 0.0034" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0077 0.0 -0.0034" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
