<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MÁLO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'málo C'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M551x539S34200482x483S1f020522x524">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="G"/>
    <place hand="P" location="neutral" offset="-0.1874 0.0 0.1324" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
