<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KLF-OSOBA-PŘIJÍT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'KLF_osoba_přijít'; written with the left hand; signed with the dominant hand, mirrored" hands="one" license="CC BY-SA 3.0" fsw="L526x521S10008474x480S2d619499x500">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="0.0541 -0.0095 0.0" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="0.0636 -0.0636 0.0" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
