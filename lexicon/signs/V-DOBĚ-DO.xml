<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="V-DOBĚ-DO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'v-době-do'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M520x539S15d4a483x461S10c50497x517S27100480x491">
  <keyframe time="350">
    <handshape hand="P" name="1-hinge"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1932" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.1932" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 -0.09 -0.1932" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1932" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 -0.09 -0.1932" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1932" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 -0.09 -0.1932" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
