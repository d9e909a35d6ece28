<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="IDENTIFIKÁTOR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'identifikátor'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M538x557S19210462x464S10018508x460S1ef10509x457S20500502x442S15d48468x530S11002491x535S20500486x520">
  <keyframe time="350">
    <handshape hand="P" name="I"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.0575 0.0 0.1732" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0076 0.0 0.1732" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <handshape hand="P" name="V-hook"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0214 0.0 -0.2894" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.081 0.0 -0.2962" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
