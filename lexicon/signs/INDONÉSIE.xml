<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="INDONÉSIE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'Indonésie'" hands="one" license="CC BY-SA 3.0" fsw="M545x509S11502456x491S29a0a489x493S29a0a510x494">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.0225 0.0 0.0225" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.045 0.0 -0.0225" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0675 0.0 0.0225" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.09 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.1125 0.0 0.0225" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.135 0.0 -0.0225" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.1575 0.0 0.0225" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.18 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
