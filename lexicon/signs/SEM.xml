<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SEM" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'sem'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M521x531S36d01479x470S10004479x501S26904505x502">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" palm="back" fingers="0.0 0.6246950475544243 -0.7808688094430303"/>
  </keyframe>
</keyframes>
