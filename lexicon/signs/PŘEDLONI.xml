<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘEDLONI" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'předloni'; not played: body symbols, face symbols; brush: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M541x570S36d00479x476S1dc02494x489S36d00479x539S20e00524x480S1dc20517x540S20500507x546S22a04525x494S36a10489x525S36a10491x462">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <place hand="P" location="neutral" offset="0.0678 0.0 0.183" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0678 0.0 0.133" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
