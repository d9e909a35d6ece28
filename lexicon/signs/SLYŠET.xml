<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SLYŠET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'slyšet'; touch: the hand turned to reach the ear" hands="one" license="CC BY-SA 3.0" fsw="M542x527S30006482x483S10020520x497S20600520x483">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="ear" offset="-0.115 0.0 -0.027" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="ear" offset="-0.115 0.03 -0.027" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="ear" offset="-0.115 0.0 -0.027" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
