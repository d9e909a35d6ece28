<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OTRAVNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'otravný C'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M533x524S31600468x488S15d02479x478S20500466x483S30142497x476">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="forehead" palm="back" fingers="left" contact="palm"/>
  </keyframe>
</keyframes>
