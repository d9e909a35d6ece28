<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="FOTBAL" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'fotbal'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M514x531S1715a492x470S20350494x516S20c00486x484S22f00488x498">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0608" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1508" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0608" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
