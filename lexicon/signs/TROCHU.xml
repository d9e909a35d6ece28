<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TROCHU" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'trochu'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M526x519S11539481x482S11551474x494S20600504x498">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
