<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="UMĚLÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'umělý B'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M530x547S2a00a497x526S11520515x491S34600482x483">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" offset="-0.0925 0.102 0.3052" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.105 0.102 0.3177" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1175 0.102 0.2927" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.13 0.102 0.3177" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172" hold="200">
    <place hand="P" location="neutral" offset="-0.1425 0.102 0.3052" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
