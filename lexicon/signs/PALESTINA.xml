<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PALESTINA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'Palestina'" hands="one" license="CC BY-SA 3.0" fsw="M509x518S1f502491x494S21800491x481">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="140">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="140">
    <handshape hand="P" name="thumb"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
