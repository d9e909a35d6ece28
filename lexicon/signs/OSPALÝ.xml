<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OSPALÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'ospalý'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M550x565S31500482x484S30602482x481S1ed10520x504S1ed18461x519S2a502517x527S2a51a462x544S2fd00501x550">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.1637 0.0 0.2612" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1162 0.0 0.1629" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.1412 0.0 0.2387" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0937 0.0 0.1854" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.1187 0.0 0.2837" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0712 0.0 0.1404" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0962 0.0 0.2387" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0487 0.0 0.1854" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.0737 0.0 0.2612" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0262 0.0 0.1629" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
