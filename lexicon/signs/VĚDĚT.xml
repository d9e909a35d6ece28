<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the flat hand's fingertips touching the forehead, the fingers tilted 60° up (not lying across the forehead), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="VĚDĚT" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="B"/>
    <place hand="P" location="forehead" offset="-0.16 -0.055 -0.01" palm="back" fingers="0.5 0 0.866"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="forehead" offset="-0.03 0 0" palm="back" fingers="0.5 0 0.866" contact="pad"/>
  </keyframe>
  <keyframe time="150" hold="200">
    <place hand="P" location="forehead" offset="-0.16 -0.05 -0.01" palm="back" fingers="0.5 0 0.866"/>
  </keyframe>
</keyframes>
