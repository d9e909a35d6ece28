<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DOKÁZAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'dokázat A'; not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M525x604S15d39483x571S30004482x489S15d5f493x581S22b04494x533S15d01502x515S20500515x507S30c30488x495S30354491x478S30350499x477">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="cheek" palm="back" fingers="0.707106781187 0.0 0.707106781187" contact="palm"/>
    <place hand="L" location="neutral" offset="-0.0261 0.0 -0.1692" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="313" hold="200">
    <place hand="P" location="cheek" offset="-0.0071 -0.012 -0.0971" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0939 0.0 -0.237" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
