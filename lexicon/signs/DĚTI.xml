<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DĚTI" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'děti'" hands="one" license="CC BY-SA 3.0" fsw="M533x519S15d50467x485S23004493x501S26606491x481S2fb06527x494">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" palm="down" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" palm="down" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.09 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
