<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="AŽ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'až A'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M546x605S1c520513x517S34c00482x483S25504525x553S1c550516x577">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.1332 0.0 0.1392" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.1332 -0.0354 0.1038" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
