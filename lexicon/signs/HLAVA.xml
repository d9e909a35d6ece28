<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the index points in and 30° up at the forehead, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="HLAVA" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="1"/>
    <place hand="P" location="forehead" offset="-0.165 -0.055 -0.027" palm="back" fingers="0.866 0 0.5"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="forehead" offset="-0.05 0 0" palm="back" fingers="0.866 0 0.5" contact="pad"/>
  </keyframe>
  <keyframe time="150" hold="200">
    <place hand="P" location="forehead" offset="-0.165 -0.05 -0.027" palm="back" fingers="0.866 0 0.5"/>
  </keyframe>
</keyframes>
