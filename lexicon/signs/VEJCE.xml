<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VEJCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'vejce'" hands="one" license="CC BY-SA 3.0" fsw="M536x539S30004482x483S10a00497x513S20600514x512">
  <keyframe time="350">
    <handshape hand="P" name="1-curved"/>
    <place hand="P" location="neck" palm="back" fingers="up" contact="palm"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="neck" offset="0.0 0.018 -0.01" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="neck" palm="back" fingers="up" contact="palm"/>
  </keyframe>
</keyframes>
