<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="STIKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'stika B'; not played: face symbols; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M540x602S14e38489x560S14e50514x559S21410520x594S27020484x537S36500483x483S32a00482x483">
  <keyframe time="350">
    <handshape hand="P" name="claw"/>
    <handshape hand="L" name="claw"/>
    <place hand="P" location="neutral" offset="-0.0665 0.0 -0.1641" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.1165 0.0 -0.1641" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1162 0.0 -0.1624" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0668 0.0 -0.1658" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1162 0.0 -0.1624" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0668 0.0 -0.1658" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1162 0.0 -0.1624" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0668 0.0 -0.1658" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.1162 0.0 -0.1624" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0668 0.0 -0.1658" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.1162 0.0 -0.1624" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0668 0.0 -0.1658" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
