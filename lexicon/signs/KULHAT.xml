<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the right index 2 cm forward and 2 cm to the signing side (the upper arm within its 70° twist), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="KULHAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'kulhat'; not played: face symbols; two hands, base; edited by hand after the import: the right hand 2 cm forward and 2 cm to the signing side (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M550x580S36300482x483S10014467x550S1001c511x546S2ba00519x524">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.0287 -0.0200 -0.0913" palm="right" fingers="down"/>
    <place hand="L" location="neutral" offset="-0.0013 0.0 -0.0642" palm="left" fingers="down"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0287 -0.0200 -0.0213" palm="right" fingers="down"/>
  </keyframe>
  <keyframe time="294" hold="200">
    <place hand="P" location="neutral" offset="0.0287 -0.0200 0.0487" palm="right" fingers="down"/>
  </keyframe>
</keyframes>
