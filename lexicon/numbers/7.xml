<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="7" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting '7'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M534x517S14c09467x483S1dc01511x487">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.084 0.0 -0.0169" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.084 0.0 0.0169" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
