<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PROJEKCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'projekce'" hands="one" license="CC BY-SA 3.0" fsw="M512x549S20320492x534S14c50488x452S26600491x495">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0017 0.0 -0.2508" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="0.0013 -0.0675 -0.1881" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
