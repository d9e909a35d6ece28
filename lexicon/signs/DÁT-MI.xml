<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DÁT-MI" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'dát_mi'" hands="one" license="CC BY-SA 3.0" fsw="M521x523S15a31479x483S15a31498x477S26524496x508">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <place hand="P" location="neutral" offset="0.0644 0.0 -0.0203" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0644 0.05 -0.0203" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
