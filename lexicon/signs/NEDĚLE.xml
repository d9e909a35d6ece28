<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NEDĚLE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'neděle'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M520x544S20500495x455S15d18479x517S20500494x503S1f710500x470S1f718479x470S15d10500x517">
  <keyframe time="350">
    <handshape hand="P" name="A"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0241 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.0258 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="A"/>
    <place hand="P" location="neutral" offset="-0.0086 0.0 -0.1796" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0103 0.0 0.1796" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
