<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZLOBIVÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'zlobivý'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M532x559S30c00482x483S20310515x544S20318470x544S25100514x507S25110468x507S33c00482x483">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.0925 0.0 0.0002" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0925 0.0 0.0002" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.07 0.0 0.0227" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.115 0.0 0.0227" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.115 0.0 0.0452" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.07 0.0 0.0452" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.07 0.0 0.0677" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.115 0.0 0.0677" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.0925 0.0 0.0902" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0925 0.0 0.0902" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
