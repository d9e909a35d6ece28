<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘED" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'před'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M519x524S2b704489x500S15d0a482x475S15d02492x479">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0136" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0136" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="0.0086 0.0 -0.0386" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="195" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0636" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
