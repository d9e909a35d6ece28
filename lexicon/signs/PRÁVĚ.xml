<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PRÁVĚ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'právě'; not played: body symbols, face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="L521x569S34400483x481S30150496x468S15d39479x546S15d31493x546S20600478x535S36d03479x522">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0453 0.0 -0.054" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0046 0.0 -0.054" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
