<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the hands close into fists that meet in front of the body, mirrored, not the right hand's edge on the stomach, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="SUŠIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'sušit'; not played: face symbols, the touch between the fists; two hands, mirrored; edited by hand after the import: the hands close into fists that meet in front of the body, not on the stomach (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M561x599S14c40537x546S14c48446x547S26502520x561S26516468x561S20340502x561S20348485x561S20500496x547S34600482x483S2f804483x588">
  <keyframe time="490">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.09 0.0 -0.0777" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.09 0.0 -0.0777" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="322" hold="200">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="0.015 0.0 -0.0777" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.015 0.0 -0.0777" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
