<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TALÍŘ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'talíř B'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x538S2d612475x493S2d60a503x493S17f33501x462S17f3b479x462S17f31501x517S17f39474x517">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0146 0.0 0.1779" palm="up" fingers="0.707106781187 0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0146 0.0 0.1779" palm="up" fingers="-0.707106781187 0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.0596 -0.0315 0.1779" palm="up" fingers="0.707106781187 0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0596 0.0315 0.1779" palm="up" fingers="-0.707106781187 0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="-0.1046 0.0 0.1779" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.1046 0.0 0.1779" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
