<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZNAK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'znak'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M550x514S15a48451x487S11042523x496S26602490x496S20500472x497">
  <keyframe time="350">
    <handshape hand="P" name="V-hook"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1194 0.0 -0.0102" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
