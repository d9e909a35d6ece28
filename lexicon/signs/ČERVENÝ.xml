<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČERVENÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'červený'; not played: face symbols; rub at the neck (the arm cannot reach the shoulder with the hand as written)" hands="one" license="CC BY-SA 3.0" fsw="M552x534S34500482x483S10b11496x511S27102537x494S21100521x503">
  <keyframe time="350">
    <handshape hand="P" name="1-hinge"/>
    <place hand="P" location="neck" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neck" offset="0.09 0.0 0.0" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neck" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neck" offset="0.09 0.0 0.0" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neck" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neck" offset="0.09 0.0 0.0" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
</keyframes>
