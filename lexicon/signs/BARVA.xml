<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BARVA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'barva'" hands="one" license="CC BY-SA 3.0" fsw="M518x559S30004482x482S14c00489x528S22130484x520">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="0.0566 0.0 0.0477" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
