<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="POLEDNE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'poledne'" hands="one" license="CC BY-SA 3.0" fsw="M518x530S20300498x493S1de02483x471S22f24493x516">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0254 0.0 -0.0627" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0254 0.0 -0.1527" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0254 0.0 -0.0627" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="L"/>
    <place hand="P" location="neutral" offset="-0.0254 0.0 -0.1527" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
