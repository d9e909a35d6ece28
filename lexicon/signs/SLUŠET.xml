<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SLUŠET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'slušet A'; not played: face symbols; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M569x620S30145477x478S18550544x550S18538524x555S20500536x539S15238544x589S15250545x486S22a04547x527S22a10546x569S30b00486x487">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.2518 0.0 -0.051" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.3018 0.0 -0.051" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.3229 0.0 -0.0938" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.3074 0.0 -0.0277" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
