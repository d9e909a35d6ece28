<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="JMÉNO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'jméno B'" hands="one" license="CC BY-SA 3.0" fsw="M541x518S2ff00482x483S1f510496x480S27102526x466">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <place hand="P" location="neutral" offset="0.0363 0.102 0.434" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.1263 0.102 0.434" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0363 0.102 0.434" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.1263 0.102 0.434" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0363 0.102 0.434" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.1263 0.102 0.434" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
