<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OPRÁVNĚNÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'oprávnění'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M518x527S15d01486x504S15d28481x488S20e00499x491S22f00493x474">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0426" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0474" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0426" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
