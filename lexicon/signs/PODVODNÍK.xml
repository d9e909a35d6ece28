<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the right fist 3 cm higher (its elbow no longer swings between two swivels), see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="PODVODNÍK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'podvodník B'; not played: body symbols, face symbols; two hands, independent; edited by hand after the import: the right fist 3 cm higher (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M571x611S16e48514x564S2df0a529x571S20310510x596S36d00479x528S35b04483x483S2df12455x569S2df12435x569S2df0a552x570S16e40468x563S20318471x594S2fd00490x555">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.1091 0.0000 -0.2341" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1591 0.0 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1035 -0.0338 -0.2341" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1535 0.045 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1027 -0.0450 -0.1461" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1526 0.09 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1148 -0.0338 -0.2341" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1647 0.045 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1091 0.0000 -0.2341" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1591 0.0 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1035 -0.0338 -0.2341" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1535 0.045 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1027 -0.0450 -0.1461" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1526 0.09 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1148 -0.0338 -0.2341" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1647 0.045 -0.1557" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.1091 0.0 -0.2641" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.1591 0.0 -0.1557" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
