<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SPOLEHLIVOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="L" note="SignWriting 'spolehlivost'; two hands, base; edited by hand after the import: the flat hand touches the stomach with its edge, not its back (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M542x580S15d39482x552S22a03513x523S20500506x546S30007482x482S15d21519x494S15d31492x557">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="stomach" palm="forward" fingers="0.707106781187 0.0 0.707106781187" contact="edge"/>
    <place hand="L" location="neutral" offset="-0.0193 0.0 -0.0913" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="stomach" offset="0.0283 -0.015 -0.0425" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
