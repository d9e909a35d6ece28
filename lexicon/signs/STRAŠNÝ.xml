<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="STRAŠNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'strašný A'; not played: body symbols, face symbols" hands="one" license="CC BY-SA 3.0" fsw="M521x575S36d00479x537S14c02486x551S21100473x556S30142482x476S34400482x489S2e601440x541">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="chest" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" offset="0.0636 0.0 0.0" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" offset="0.0636 0.0 -0.0636" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" offset="0.0 0.0 -0.0636" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" offset="0.0636 0.0 0.0" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" offset="0.0636 0.0 -0.0636" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chest" offset="0.0 0.0 -0.0636" palm="back" fingers="left" contact="palm"/>
  </keyframe>
  <keyframe time="254" hold="200">
    <place hand="P" location="chest" palm="back" fingers="left" contact="palm"/>
  </keyframe>
</keyframes>
