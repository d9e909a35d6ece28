<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the thumb and index grasp the earlobe (the SignWriting's grasp contact S208), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="ŽENA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'žena'; the grasp of the earlobe by hand (lexicon/NOTES.md); not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M540x528S33000476x483S20800512x518S1d540519x488">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="F"/>
    <place hand="P" location="ear" offset="0 0 -0.025" palm="left" fingers="0 0.6 0.8" contact="thumb"/>
  </keyframe>
</keyframes>
