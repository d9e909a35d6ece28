<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BUDĚJOVICE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'Budějovice'" hands="one" license="CC BY-SA 3.0" fsw="M547x539S30004482x483S10010486x509S20e00504x519S25500519x510S25500534x510">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neck" palm="left" fingers="up" contact="thumb"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neck" offset="0.0 -0.0354 0.0354" palm="left" fingers="up" contact="thumb"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neck" offset="0.0 -0.0708 0.0708" palm="left" fingers="up" contact="thumb"/>
  </keyframe>
</keyframes>
