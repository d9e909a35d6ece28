<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VLAŠTOVKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'vlaštovka'; written with the left hand; signed with the dominant hand, mirrored; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M557x585S36d00480x560S2ff00478x483S1155a527x552S22a05537x571">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" offset="0.2839 0.0 -0.0405" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.207 0.0 -0.0447" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
