<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HODINY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'hodiny B'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M545x534S34400482x483S1ea12518x511S2e10e524x466">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="-0.1366 0.102 0.1968" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0916 0.147 0.1968" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1366 0.192 0.1968" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1816 0.147 0.1968" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.1366 0.102 0.1968" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
