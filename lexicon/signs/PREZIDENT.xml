<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the C's fingertips on the forehead above the eye, sliding out to the temple with the fingers tilted 60° up (not the C lying across the forehead), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="PREZIDENT" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="C"/>
    <place hand="P" location="forehead" offset="-0.03 0 0.02" palm="back" fingers="0.5 0 0.866" contact="fingertip"/>
  </keyframe>
  <keyframe time="250" hold="200">
    <place hand="P" location="forehead" offset="-0.12 0 0.02" palm="back" fingers="0.5 0 0.866" contact="fingertip"/>
  </keyframe>
</keyframes>
