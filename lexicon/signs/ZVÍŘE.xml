<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZVÍŘE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'zvíře B'; not played: body symbols; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M523x520S20300508x505S37707486x512S10e20502x480S20600477x499">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0203 0.0 -0.0593" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="366" hold="200">
    <handshape hand="P" name="V"/>
    <place hand="P" location="neutral" offset="0.0204 0.0 0.0593" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
