<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="RŮZNĚ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'různě'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M543x555S26626502x481S10058481x507S10050512x507S23714457x465S2fc00493x544S23700504x445">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0451 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1351 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1351 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1351 0.0 0.0" palm="down" fingers="0.0 -0.7808688094430303 0.6246950475544243"/>
    <place hand="L" location="neutral" offset="0.1351 0.0 0.0" palm="down" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1351 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1351 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1351 0.0 0.0" palm="down" fingers="0.0 -0.7808688094430303 0.6246950475544243"/>
    <place hand="L" location="neutral" offset="0.1351 0.0 0.0" palm="down" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1351 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1351 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.1351 0.0 0.0" palm="down" fingers="0.0 -0.7808688094430303 0.6246950475544243"/>
    <place hand="L" location="neutral" offset="0.1351 0.0 0.0" palm="down" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
</keyframes>
