<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MORAVA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'Morava'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M521x518S14c12466x495S36d00479x483S22122451x494S22122459x494">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
