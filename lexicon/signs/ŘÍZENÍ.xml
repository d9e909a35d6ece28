<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŘÍZENÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'řízení'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M548x539S20330512x511S20330473x511S36d00479x535S36d00479x462S27107521x490S27115454x493">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.1322 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1958 -0.0636 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1322 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1958 -0.0636 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1322 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1958 -0.0636 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.2594 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1958 -0.0636 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.2594 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1958 -0.0636 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.2594 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
