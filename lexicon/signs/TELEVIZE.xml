<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TELEVIZE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'televize A'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M518x531S10008497x501S10e02488x487S22f04491x469S20500482x502">
  <keyframe time="350">
    <handshape hand="P" name="V"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0171" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0729" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0171" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
