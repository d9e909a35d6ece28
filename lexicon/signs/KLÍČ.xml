<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KLÍČ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'klíč A'" hands="one" license="CC BY-SA 3.0" fsw="M513x530S1ea40488x471S2a500492x497">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="0.0225 0.0 0.0225" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0225 0.0 0.045" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0225 0.0 0.0675" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 0.09" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
