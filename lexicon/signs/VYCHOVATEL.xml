<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VYCHOVATEL" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'vychovatel A'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M515x541S2035a500x526S10e20495x496S20500486x526S2a500492x459">
  <keyframe time="350">
    <handshape hand="P" name="V"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0987" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.025 0.0 0.1212" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.025 0.0 0.1437" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.1662" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
