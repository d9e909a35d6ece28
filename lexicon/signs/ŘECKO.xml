<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŘECKO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'Řecko B'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M519x531S1000a481x505S10040492x501S20600495x489S22f04494x469">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1019" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0119" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1019" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
