<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SP5" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'sp5'; not played: face symbols; touch at the cheek (the arm cannot reach the ear with the hand as written)" hands="one" license="CC BY-SA 3.0" fsw="M530x524S34f00482x489S30346482x476S20500520x511S1ce10501x493">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="F"/>
    <place hand="P" location="cheek" palm="left" fingers="up" contact="palm"/>
  </keyframe>
</keyframes>
