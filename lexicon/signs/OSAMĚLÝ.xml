<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OSAMĚLÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'osamělý'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M563x553S10000520x523S35b04482x483S2ea32538x519">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="-0.1264 0.0 0.0917" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1014 0.0 0.0667" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1264 0.0 0.0417" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1514 0.0 0.0667" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1264 0.0 0.0917" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1014 0.0 0.0667" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1264 0.0 0.0417" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1514 0.0 0.0667" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.1264 0.0 0.0917" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
