<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="AKTIVA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'aktiva'; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M537x523S10010463x477S10012472x483S20602508x486S20500508x512S22b04521x491">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="0.0559 0.0 -0.0051" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0559 0.0 -0.0951" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
