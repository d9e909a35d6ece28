<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PALAČINKY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'palačinky'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M543x530S10032513x471S1003a456x471S2eb24479x497S2eb24505x498">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.1332 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 -0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 -0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.2232 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0432 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1332 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 -0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 -0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.2232 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0432 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1332 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 -0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 -0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.2232 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0432 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1332 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 -0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 -0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.2232 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0432 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1782 0.0 0.045" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0882 0.0 0.045" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.1332 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.0" palm="up" fingers="right"/>
  </keyframe>
</keyframes>
