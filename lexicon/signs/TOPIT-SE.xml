<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TOPIT-SE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'topit se (pod vodou)'; (pod vodou); two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M516x538S1500a485x473S11500487x472S22b04489x508S22620484x462">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="claw"/>
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0034" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0934" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
