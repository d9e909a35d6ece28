<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OSOVÁ-SOUMĚRNOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'osová souměrnost'; two hands, mirrored; not played: body symbols" hands="both" license="CC BY-SA 3.0" fsw="L546x520S15d10501x493S15d18481x493S20500496x479S2a208523x492S2a210454x491 L513x523S37b00494x497S37b00505x503S20314487x502S20310498x508S26520495x477 L508x541S10040493x459S22c04492x499">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0389 0.0 0.045" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0511 0.0 0.045" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0839 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0961 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0389 0.0 -0.045" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0511 0.0 -0.045" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0061 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0061 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0373 0.0 0.0203" palm="right" fingers="down"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0373 -0.05 0.0203" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="392" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 -0.14" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
