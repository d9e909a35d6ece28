<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TOMAS" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting '_Tomas'; written with the left hand; signed with the dominant hand, mirrored; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M546x544S31400482x482S33e00482x482S17d3e492x521S22f04511x529S22114511x519S2fb06540x521">
  <keyframe time="350">
    <handshape hand="P" name="flat-O"/>
    <place hand="P" location="neutral" offset="0.0498 0.0 0.1222" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0498 0.0 0.0322" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0498 0.0 0.1222" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0498 0.0 0.0322" palm="up" fingers="right"/>
  </keyframe>
</keyframes>
