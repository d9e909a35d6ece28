<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BLÍZKO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'blízko'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M535x521S10002505x492S26b04482x479S20500466x479S10009491x491">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0027 0.0 0.022" palm="back" fingers="0.7808688094430303 0.6246950475544243 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0027 0.0 0.022" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.0027 0.0 0.022" palm="back" fingers="0.7808688094430303 0.6246950475544243 0.0"/>
  </keyframe>
</keyframes>
