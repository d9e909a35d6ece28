<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SESTRA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'sestra'; touch at the cheek (the arm cannot reach the ear with the hand as written); touch at the cheek (the arm cannot reach the ear with the hand as written); two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M534x521S2ff00482x483S15b10509x494S15b18481x493S20602524x493S20602468x495">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="cheek" palm="left" fingers="up" contact="palm"/>
    <place hand="L" location="cheek" palm="right" fingers="up" contact="palm"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="cheek" offset="0.018 0.0 -0.01" palm="left" fingers="up"/>
    <place hand="L" location="cheek" offset="-0.018 0.0 -0.01" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="cheek" palm="left" fingers="up" contact="palm"/>
    <place hand="L" location="cheek" palm="right" fingers="up" contact="palm"/>
  </keyframe>
</keyframes>
