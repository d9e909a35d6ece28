<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="CD" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'CD'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M541x514S15d48459x487S19a12483x486S2a502508x491">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.023 0.0 0.0017" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.023 0.0 -0.0017" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.0005 0.0 -0.0208" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.022 0.0 0.0242" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0445 0.0 -0.0208" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="0.067 0.0 0.0017" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
