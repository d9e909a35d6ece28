<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PROTO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'proto'; not played: body symbols, face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="L538x584S31600479x483S36d01479x523S15d39499x561S15d31515x559S20600508x545">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.1241 0.0 -0.1353" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.1741 0.0 -0.1353" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
