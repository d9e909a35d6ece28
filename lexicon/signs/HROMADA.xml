<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HROMADA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'hromada'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M525x524S14c39480x476S15051475x496S2a208502x494">
  <keyframe time="350">
    <handshape hand="P" name="claw"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0712" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0712" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0262" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0712" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1162" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0712" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
