<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the index points back at the chest from the signing side, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="JÁ" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="1"/>
    <place hand="P" location="chest" offset="-0.04 -0.175 0.027" palm="left" fingers="-0.4 0.9 0"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="chest" palm="left" fingers="-0.4 0.9 0" contact="fingertip"/>
  </keyframe>
  <keyframe time="150" hold="200">
    <place hand="P" location="chest" offset="-0.04 -0.17 0.027" palm="left" fingers="-0.4 0.9 0"/>
  </keyframe>
</keyframes>
