<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KAPITÁL" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'kapitál'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M519x524S15d38480x498S1e102493x500S20500498x493S22a04500x477">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0058 0.0 -0.0534" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
