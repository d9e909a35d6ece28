<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŽLUTÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'žlutý'" hands="one" license="CC BY-SA 3.0" fsw="M550x548S19a10522x489S2ff00482x483S2e200525x516">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neutral" offset="-0.1874 0.0 0.3527" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.1649 -0.0225 0.3527" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.2099 -0.045 0.3527" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.1649 -0.0675 0.3527" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.1874 -0.09 0.3527" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
