<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VÝCHOD" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'východ E'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M532x526S15a1a469x509S10014481x474S2d205499x502">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0881" palm="right" fingers="down"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0881" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.0239 0.0 0.0881" palm="right" fingers="down"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.0239 0.0 0.1517" palm="right" fingers="down"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="0.025 0.0 0.1517" palm="right" fingers="down"/>
  </keyframe>
  <keyframe time="254" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0881" palm="right" fingers="down"/>
  </keyframe>
</keyframes>
