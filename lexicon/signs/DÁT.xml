<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DÁT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'dát B (někomu)'; (někomu)" hands="one" license="CC BY-SA 3.0" fsw="M542x515S15d30458x485S26706478x490S2f900531x510">
  <keyframe time="438">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="490" hold="200">
    <place hand="P" location="neutral" offset="-0.14 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
