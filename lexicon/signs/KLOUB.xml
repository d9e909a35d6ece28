<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KLOUB" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'kloub A'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M547x522S11002497x503S1100a476x507S37705523x511S37707453x515S27220484x479">
  <keyframe time="350">
    <handshape hand="P" name="V-hook"/>
    <handshape hand="L" name="V-hook"/>
    <place hand="P" location="neutral" offset="-0.0112 0.0 0.0136" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0112 0.0 -0.0136" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0112 0.0 0.0136" palm="back" fingers="0.7808688094430303 -0.6246950475544243 0.0"/>
    <place hand="L" location="neutral" offset="0.0112 0.0 -0.0136" palm="back" fingers="-0.7808688094430303 -0.6246950475544243 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0112 0.0 0.0136" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0112 0.0 -0.0136" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0112 0.0 0.0136" palm="back" fingers="0.7808688094430303 -0.6246950475544243 0.0"/>
    <place hand="L" location="neutral" offset="0.0112 0.0 -0.0136" palm="back" fingers="-0.7808688094430303 -0.6246950475544243 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0112 0.0 0.0136" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0112 0.0 -0.0136" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.0112 0.0 0.0136" palm="back" fingers="0.7808688094430303 -0.6246950475544243 0.0"/>
    <place hand="L" location="neutral" offset="0.0112 0.0 -0.0136" palm="back" fingers="-0.7808688094430303 -0.6246950475544243 0.0"/>
  </keyframe>
</keyframes>
