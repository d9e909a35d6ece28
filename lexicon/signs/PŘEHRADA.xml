<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘEHRADA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'přehrada'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M540x528S15b20521x473S15b28468x473S37d0b532x489S37d03461x489S22b03505x504S22b15472x504">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="-0.1196 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1196 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.056 0.0 -0.0636" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.056 0.0 -0.0636" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
