<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VLNY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'vlny'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x613S14c50503x582S14c58467x581S31400482x482S34c00482x482S2c720498x547S2c721473x547">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.062 0.0 -0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.062 0.0 0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="-0.013 0.0 0.0666" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.111 0.0 0.0734" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="-0.062 0.0 0.1366" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.062 0.0 0.1434" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0221 0.0 0.1514" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1461 0.0 0.1582" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294" hold="200">
    <place hand="P" location="neutral" offset="0.037 0.0 0.2356" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.161 0.0 0.2424" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
