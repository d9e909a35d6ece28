<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ROVNÁTKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'rovnátka A'" hands="one" license="CC BY-SA 3.0" fsw="M541x531S2ff00482x483S20500487x499S20500504x499S11802514x495S26506493x517">
  <keyframe time="350">
    <handshape hand="P" name="CH"/>
    <place hand="P" location="cheek" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="cheek" offset="-0.06 -0.012 0.0" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
