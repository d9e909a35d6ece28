<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MRTVÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'mrtvý'" hands="one" license="CC BY-SA 3.0" fsw="M523x515S15d30504x489S2a200477x485">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 0.045" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 -0.045" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
