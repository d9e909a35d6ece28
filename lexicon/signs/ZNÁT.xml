<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the flat hand's fingertips tapping the side of the forehead, the fingers tilted 60° up (not lying across the forehead), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="ZNÁT" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="B"/>
    <place hand="P" location="forehead" offset="-0.19 -0.045 -0.01" palm="back" fingers="0.5 0 0.866"/>
  </keyframe>
  <keyframe time="120">
    <place hand="P" location="forehead" offset="-0.06 0 0" palm="back" fingers="0.5 0 0.866" contact="pad"/>
  </keyframe>
  <keyframe time="120">
    <place hand="P" location="forehead" offset="-0.19 -0.045 -0.01" palm="back" fingers="0.5 0 0.866"/>
  </keyframe>
  <keyframe time="120" hold="200">
    <place hand="P" location="forehead" offset="-0.06 0 0" palm="back" fingers="0.5 0 0.866" contact="pad"/>
  </keyframe>
</keyframes>
