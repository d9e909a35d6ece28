<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="POHOTOVOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'pohotovost'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M522x517S15d39480x494S15d41478x483S20600500x506S2f700508x497">
  <keyframe time="245" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
