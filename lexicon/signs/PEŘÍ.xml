<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PEŘÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'peří A'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M521x530S1ce10499x500S1ce18479x500S26a00494x470S20e00501x486">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0061 -0.09 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0061 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0061 -0.09 0.0" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
