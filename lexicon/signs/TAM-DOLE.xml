<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TAM-DOLE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'tam-dole'; written with the left hand; signed with the dominant hand, mirrored; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M549x550S25505530x531S32105482x482S1001b516x510">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="0.2701 0.0 0.2036" palm="-0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 -0.707106781187"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.2951 -0.0354 0.1786" palm="-0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 -0.707106781187"/>
  </keyframe>
</keyframes>
