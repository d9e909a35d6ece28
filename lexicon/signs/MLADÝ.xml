<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MLADÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'mladý A'; not played: body symbols; brush: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M555x529S36d00479x471S19a01527x497S20e00512x505S36d00480x525S22f00505x487">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0 0.0 0.09" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 0.09" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
