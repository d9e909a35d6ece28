<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'to'" hands="one" license="CC BY-SA 3.0" fsw="M516x517S10b51486x484S22a04485x502">
  <keyframe time="350">
    <handshape hand="P" name="1-hinge"/>
    <place hand="P" location="neutral" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 -0.05" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
