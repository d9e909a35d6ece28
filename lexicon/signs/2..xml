<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="2." source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '2. (pořadí) D'; (pořadí)" hands="one" license="CC BY-SA 3.0" fsw="M524x513S1dc02494x487S22f02476x488">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
