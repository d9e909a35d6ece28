<?xml version="1.0" encoding="UTF-8"?>
<!-- imported by `signtrans lexicon import-fsw`, then edited by hand: the floor-plane circle in front of the cheek, not behind it toward the ear, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="NESLYŠET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'neslyšet'; not played: face symbols; touch: the hand turned to reach the cheek; touch at the cheek (the arm cannot reach the ear with the hand as written); the circle moved in front of the touch by hand (lexicon/NOTES.md)" hands="one" license="CC BY-SA 3.0" fsw="M578x586S30142482x476S33000476x489S10011518x507S20500530x506S34300482x489S2f700530x570S14c00553x511S22a06540x529S2e10e557x546">
  <keyframe time="245">
    <handshape hand="P" name="1"/>
    <place hand="P" location="cheek" palm="back" fingers="up" contact="palm"/>
  </keyframe>
  <keyframe time="161">
    <place hand="P" location="cheek" offset="-0.05 -0.012 -0.01" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="cheek" offset="-0.095 -0.057 -0.01" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="cheek" offset="-0.05 -0.102 -0.01" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="cheek" offset="-0.005 -0.057 -0.01" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="178" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="cheek" offset="-0.05 -0.012 -0.01" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
