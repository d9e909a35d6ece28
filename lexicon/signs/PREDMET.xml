<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PREDMET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'predmet'" hands="one" license="CC BY-SA 3.0" fsw="M520x522S1ce30481x478S27102505x482">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
