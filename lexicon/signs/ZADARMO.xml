<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZADARMO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'zadarmo'; rub: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M516x521S15d37488x490S15d51493x498S21100483x480">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0169 0.0 0.0271" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.017 0.0 -0.0271" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
