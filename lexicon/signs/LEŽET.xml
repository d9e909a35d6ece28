<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="LEŽET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'ležet A'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M541x541S10030511x480S10038473x480S37800516x509S37800480x508S22a14528x511S22a04458x510S37104476x459">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0688 0.0 0.0" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0688 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0688 0.0 -0.05" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0688 0.0 -0.05" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
