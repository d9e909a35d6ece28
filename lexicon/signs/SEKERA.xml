<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SEKERA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'sekera'" hands="one" license="CC BY-SA 3.0" fsw="M529x515S15d40471x486S23504492x490S2f700502x508">
  <keyframe time="245">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" palm="left" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" palm="left" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="98" hold="200">
    <place hand="P" location="neutral" palm="left" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
</keyframes>
