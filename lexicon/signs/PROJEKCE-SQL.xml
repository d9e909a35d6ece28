<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PROJEKCE-SQL" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'projekce sql'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M552x555S14c20529x444S14c28448x446S2f900534x479S2f900454x479S22b03508x472S22b15470x473S1ed26503x509S1ed2e480x509S22a24494x540">
  <keyframe time="547">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.2103 0.0 0.2152" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2187 0.0 0.2016" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="472">
    <place hand="P" location="neutral" offset="-0.1467 0.0 0.1516" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1551 0.0 0.138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="359" hold="200">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.1467 0.0 0.1016" palm="forward" fingers="right"/>
    <place hand="L" location="neutral" offset="0.1551 0.0 0.088" palm="forward" fingers="left"/>
  </keyframe>
</keyframes>
