<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TÝKAT-SE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'týkat se'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="L527x530S15a5a474x518S1c551497x471S20500474x506S22a03487x497S22b07503x497">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.0191 0.0 0.1002" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0445 0.0 0.1638" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
