<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="POSLOUCHAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'poslouchat A (být poslušný)'; (být poslušný); not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M575x583S15d39484x560S15d40498x556S21100520x561S27100535x562S35b04482x483">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0131 0.0 -0.1285" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0368 0.0 -0.1285" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0092 -0.09 -0.1218" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0092 0.0 -0.1218" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0092 -0.09 -0.1218" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0092 0.0 -0.1218" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0092 -0.09 -0.1218" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
