<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DOPORUČIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'doporučit A (mě)'; (mě); two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M540x588S2ff00482x483S15d3a493x552S15d01507x503S15d32499x556S20500506x577S20500530x558S2a602514x526" variants="C=M530x589S2ff00482x483S15d3a482x552S15d21507x503S15d30495x563S29504499x519S20500511x561">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="stomach" palm="back" fingers="0.707106781187 0.0 0.707106781187" contact="palm"/>
    <place hand="L" location="neutral" offset="-0.1041 0.0 -0.0709" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="stomach" offset="0.0379 -0.012 -0.0386" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="stomach" offset="0.0829 -0.012 -0.0071" palm="up" fingers="left"/>
  </keyframe>
</keyframes>
