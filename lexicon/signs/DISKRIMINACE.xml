<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DISKRIMINACE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'diskriminace'; rub: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M520x535S14c37493x509S14c51480x505S2df08491x464S21100493x488">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.0457 0.0 -0.0136" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0007 -0.045 -0.0136" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0443 0.0 -0.0136" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0007 0.045 -0.0136" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0457 0.0 -0.0136" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
