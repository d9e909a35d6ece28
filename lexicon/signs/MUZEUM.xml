<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MUZEUM" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'muzeum A'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M569x526S11500459x493S11508431x494S26500464x474S26510435x474S26510490x475S26510538x474S26500512x474S26500555x474S26826494x510S2fb06553x493">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.0349 0.0 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0349 0.0 -0.0034" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0349 -0.05 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0349 -0.05 -0.0034" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0349 -0.1 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0349 -0.1 -0.0034" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0349 -0.15 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0349 -0.15 -0.0034" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <place hand="P" location="neutral" offset="-0.2349 -0.15 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.1651 -0.15 -0.0034" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
