<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the curved index's fingertip taps the chin from below, not the palm on the neck, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="VEJCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'vejce'; edited by hand after the import: the curved index taps the chin (lexicon/NOTES.md)" hands="one" license="CC BY-SA 3.0" fsw="M536x539S30004482x483S10a00497x513S20600514x512">
  <keyframe time="350">
    <handshape hand="P" name="1-curved"/>
    <place hand="P" location="chin" palm="back" fingers="up" contact="fingertip"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="chin" offset="0.0 -0.074 -0.09" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="chin" palm="back" fingers="up" contact="fingertip"/>
  </keyframe>
</keyframes>
