<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the bent fingers touch the ear, the G hand 45° up from its written direction, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="REGISTR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="L" note="SignWriting 'registr'; the touch and the G hand's direction changed by hand (lexicon/NOTES.md)" hands="one" license="CC BY-SA 3.0" fsw="M542x606S30007482x482S20500512x474S18517523x483S1f026518x555S22a04520x591">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <place hand="P" location="ear" palm="left" fingers="up" contact="fingertip"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="G"/>
    <place hand="P" location="ear" offset="-0.0014 0.0 -0.0656" palm="forward" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
