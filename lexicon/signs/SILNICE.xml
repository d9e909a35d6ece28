<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SILNICE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'silnice B'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M532x540S15d48468x513S15d40513x513S2dc1e473x461S2dc0e511x461">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.0908 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0908 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.0683 0.0225 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1133 0.0225 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0458 -0.0225 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1358 -0.0225 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0233 0.0225 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1583 0.0225 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.0008 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1808 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
