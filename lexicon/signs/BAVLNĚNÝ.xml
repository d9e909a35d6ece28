<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BAVLNĚNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'bavlněný'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M516x515S17610500x499S17618484x499S20600488x485">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="O"/>
    <handshape hand="L" name="O"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
