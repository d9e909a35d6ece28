<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PAMATOVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'pamatovat'; touch at the forehead (the arm cannot reach the ear with the hand as written)" hands="one" license="CC BY-SA 3.0" fsw="M536x518S30007482x483S17700516x480S20600503x465">
  <keyframe time="350">
    <handshape hand="P" name="O"/>
    <place hand="P" location="forehead" palm="back" fingers="up" contact="fist"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="forehead" offset="0.0 -0.005 -0.035" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="forehead" palm="back" fingers="up" contact="fist"/>
  </keyframe>
</keyframes>
