<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the C's fingertips on the side of the forehead, palm toward the head, moving down (as MANŽELKA at the cheek; not the C lying across the forehead), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="MANŽEL" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="C"/>
    <place hand="P" location="forehead" offset="-0.06 0.01 0.03" palm="left" fingers="0 0.6 0.8" contact="fingertip"/>
  </keyframe>
  <keyframe time="250" hold="200">
    <place hand="P" location="forehead" offset="-0.06 0.01 -0.03" palm="left" fingers="0 0.6 0.8" contact="fingertip"/>
  </keyframe>
</keyframes>
