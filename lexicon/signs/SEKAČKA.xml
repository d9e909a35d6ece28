<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SEKAČKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'sekačka A'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M539x538S14420497x497S14428479x503S21410501x530S26b02521x499S26b16461x504S26520490x477S2fb00490x463">
  <keyframe time="350">
    <handshape hand="P" name="4"/>
    <handshape hand="L" name="4"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.001 0.0 0.0203" palm="forward" fingers="0.6246950475544243 0.0 0.7808688094430303"/>
    <place hand="L" location="neutral" offset="0.001 0.0 -0.0203" palm="forward" fingers="-0.6246950475544243 0.0 0.7808688094430303"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.001 0.0 0.0203" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.001 0.0 -0.0203" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.001 0.0 0.0203" palm="forward" fingers="0.6246950475544243 0.0 0.7808688094430303"/>
    <place hand="L" location="neutral" offset="0.001 0.0 -0.0203" palm="forward" fingers="-0.6246950475544243 0.0 0.7808688094430303"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.001 -0.05 0.0203" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.001 -0.05 -0.0203" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
