<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TĚHOTNÁ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'těhotná'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M521x533S14c04491x496S36d00479x489S36d00479x529S26500495x466">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0 -0.05 0.0" palm="back" fingers="down"/>
  </keyframe>
</keyframes>
