<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SLYŠET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'slyšet'; touch at the cheek (the arm cannot reach the ear with the hand as written)" hands="one" license="CC BY-SA 3.0" fsw="M542x527S30006482x483S10020520x497S20600520x483">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="cheek" palm="forward" fingers="up" contact="back"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="cheek" offset="0.0 -0.045 -0.01" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="cheek" palm="forward" fingers="up" contact="back"/>
  </keyframe>
</keyframes>
