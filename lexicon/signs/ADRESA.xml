<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ADRESA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'adresa'; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M529x523S15a37478x488S11551486x498S20500470x489S20500482x478S2a208506x482">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <place hand="P" location="neutral" offset="0.0339 0.0 0.0373" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0789 0.0 0.0823" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1239 0.0 0.0373" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0789 0.0 -0.0077" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" offset="0.0339 0.0 0.0373" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
