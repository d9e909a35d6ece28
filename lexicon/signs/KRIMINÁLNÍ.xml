<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KRIMINÁLNÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'kriminální'; not played: body symbols; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M521x528S36d00479x473S1ea01465x485S20500460x482S2a531448x503">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="0.0318 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0159 0.0 0.0477" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0636 0.0 0.0318" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="0.0636 0.0 0.0636" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
