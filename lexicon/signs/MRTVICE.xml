<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MRTVICE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'mrtvice'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M536x547S33b00482x483S18002501x471S22d04520x497">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <place hand="P" location="neutral" offset="0.0024 0.102 0.434" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <place hand="P" location="neutral" offset="0.0024 0.102 0.234" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
