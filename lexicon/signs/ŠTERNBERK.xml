<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the C beside the temple with the palm toward the head, not on the ear with the palm back, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="ŠTERNBERK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'Šternberk B'; the place (the temple, not the ear) and the hand's turn changed by hand (lexicon/NOTES.md); not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M573x519S34500482x483S1ea01520x490S21404529x514S2e500550x485">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="eyes" offset="-0.08 0.02 0" palm="left" fingers="0 0.6 0.8" contact="fist"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.0939 0.01 -0.0139" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.0689 0.01 -0.0389" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.0939 0.01 -0.0639" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.1189 0.01 -0.0389" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.0939 0.01 -0.0139" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.0689 0.01 -0.0389" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="eyes" offset="-0.0939 0.01 -0.0639" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="eyes" offset="-0.1189 0.01 -0.0389" palm="left" fingers="0 0.6 0.8"/>
  </keyframe>
</keyframes>
