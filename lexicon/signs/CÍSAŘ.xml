<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the C's fingertips circling on the side of the forehead, the fingers tilted 60° up (not the C lying across the forehead), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="CÍSAŘ" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="C"/>
    <place hand="P" location="forehead" offset="-0.06 0 0.075" palm="back" fingers="0.5 0 0.866" contact="fingertip"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="forehead" offset="-0.095 0 0.04" palm="back" fingers="0.5 0 0.866" contact="fingertip"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="forehead" offset="-0.06 0 0.005" palm="back" fingers="0.5 0 0.866" contact="fingertip"/>
  </keyframe>
  <keyframe time="150" hold="200">
    <place hand="P" location="forehead" offset="-0.025 0 0.04" palm="back" fingers="0.5 0 0.866" contact="fingertip"/>
  </keyframe>
</keyframes>
