<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DOPLŇKY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'doplňky B'; not played: body symbols; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M561x524S36d00479x491S20500528x504S1ea44508x503S26904545x502S1ea40538x476">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.1017 0.0 -0.0932" palm="right" fingers="back"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="0.1017 0.0 -0.0932" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
