<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the SignWriting form of 'Čína', see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="ČÍNSKÝ" hands="one" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); no entry source tag: the form of 'Čína', taken for the adjective" confidence="L" note="the noun's SignWriting form (Čína: the index rubbing across the chest, then right, then down) for the adjective; the provisional index beside the eyes never reached them" license="CC BY-SA 3.0" fsw="M523x521S36d00479x480S10002479x487S21100479x506S22a06494x506S22a04510x506">
  <keyframe time="300">
    <handshape hand="P" name="1"/>
    <place hand="P" location="chest" offset="0.04 0 0" palm="back" fingers="left" contact="pad"/>
  </keyframe>
  <keyframe time="250">
    <place hand="P" location="chest" offset="-0.04 0 0" palm="back" fingers="left" contact="pad"/>
  </keyframe>
  <keyframe time="250" hold="200">
    <place hand="P" location="chest" offset="-0.04 0 -0.06" palm="back" fingers="left" contact="pad"/>
  </keyframe>
</keyframes>
