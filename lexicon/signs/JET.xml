<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="JET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'jet B'" hands="one" license="CC BY-SA 3.0" fsw="M507x526S15a50494x499S26500493x475">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <place hand="P" location="neutral" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0 -0.05 0.0" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
