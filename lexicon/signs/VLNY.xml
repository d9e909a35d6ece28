<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VLNY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'vlny'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x613S14c50503x582S14c58467x581S31400482x482S34c00482x482S2c720498x547S2c721473x547">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0313 0.0 -0.2387" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0823 0.0 -0.3116" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0073 0.0 -0.2483" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1313 0.0 -0.2416" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="-0.0417 0.0 -0.1783" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0823 0.0 -0.1716" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0424 0.0 -0.1635" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1664 0.0 -0.1568" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="294" hold="200">
    <place hand="P" location="neutral" offset="0.0573 0.0 -0.0793" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1813 0.0 -0.0726" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
