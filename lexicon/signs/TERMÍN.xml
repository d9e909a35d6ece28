<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TERMÍN" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'termín'; not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M527x571S15d48455x542S10002474x556S35a00482x483S10001504x513S2880d507x547">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.1346 0.0 -0.0811" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1772 0.0 -0.0269" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="0.1452 0.0 -0.1058" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="189" hold="200">
    <place hand="P" location="neutral" offset="0.17 0.0 -0.1165" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
