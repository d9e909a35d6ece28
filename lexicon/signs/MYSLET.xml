<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the index's pad circling on the side of the forehead, pointing in and 30° up (as HLAVA), not the thumb of an upright index, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="MYSLET" hands="one" source="provisional: iconic placeholder by the signtrans authors, no ČZJ source" confidence="L" note="provisional">
  <keyframe time="300">
    <handshape hand="P" name="1"/>
    <place hand="P" location="forehead" offset="-0.03 0 0.035" palm="back" fingers="0.866 0 0.5" contact="pad"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="forehead" offset="-0.065 0 0" palm="back" fingers="0.866 0 0.5" contact="pad"/>
  </keyframe>
  <keyframe time="150">
    <place hand="P" location="forehead" offset="-0.03 0 -0.035" palm="back" fingers="0.866 0 0.5" contact="pad"/>
  </keyframe>
  <keyframe time="150" hold="200">
    <place hand="P" location="forehead" offset="0.005 0 0" palm="back" fingers="0.866 0 0.5" contact="pad"/>
  </keyframe>
</keyframes>
