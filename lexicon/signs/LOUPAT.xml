<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the cup is the left hand holding the fruit and the right hand peels above it, not the right hand alone with its cup pointing back across the body, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="LOUPAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'loupat B (ovoce)'; (ovoce); not played: face symbols; edited by hand after the import: the cup is the left hand holding the fruit, the right hand peels above it (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M542x599S15436480x584S1c551487x558S26b05514x556S35700482x483S33b10493x508">
  <keyframe time="350">
    <handshape hand="L" name="C"/>
    <place hand="L" location="neutral" offset="0.0831 0.0 -0.2057" palm="up" fingers="right"/>
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="0.0631 0.0 -0.1257" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0631 0.0 -0.1257" palm="down" fingers="0.4226182617 -0.906307787 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0631 0.0 -0.1257" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="0.0631 0.0 -0.1257" palm="down" fingers="0.4226182617 -0.906307787 0.0"/>
  </keyframe>
</keyframes>
