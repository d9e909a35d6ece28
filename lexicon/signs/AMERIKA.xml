<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="AMERIKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'Amerika'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M530x540S14c0a470x480S14c02499x477S20700492x461S2e621487x506">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="0.0253 0.0 0.0102" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1019 0.0 -0.0102" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="0.0253 0.0 -0.0534" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1019 0.0 -0.0738" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.0383 0.0 -0.0534" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.0738" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0102" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.0102" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="0.0253 0.0 0.0102" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1019 0.0 -0.0102" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="0.0253 0.0 -0.0534" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.1019 0.0 -0.0738" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.0383 0.0 -0.0534" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.0738" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="254" hold="200">
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0102" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.0102" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
