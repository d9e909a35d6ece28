<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NECHÁPAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'nechápat A'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M550x548S15020525x480S26504530x514S20320530x533S30342482x476">
  <keyframe time="350">
    <handshape hand="P" name="claw"/>
    <place hand="P" location="neutral" offset="-0.1908 0.0 0.373" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.1908 0.05 0.373" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
