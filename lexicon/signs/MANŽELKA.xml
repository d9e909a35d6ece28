<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the fingertips of the C touch the cheek, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="MANŽELKA" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="C"/>
    <place hand="P" location="cheek" offset="0 -0.02 0.045" palm="left" fingers="up" contact="fingertip"/>
  </keyframe>
  <keyframe time="250" hold="200">
    <place hand="P" location="cheek" offset="0 -0.02 -0.045" palm="left" fingers="up" contact="fingertip"/>
  </keyframe>
</keyframes>
