<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŘETĚZEC" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'řetězec v2'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M569x528S10019478x498S10011503x497S22b06522x499S22b12451x499S11520554x485S21600438x472S11528431x484S21600554x472">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0281 0.0 -0.0407" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0213 0.0 -0.0474" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.1181 0.0 -0.0407" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1113 0.0 -0.0474" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.1181 0.0 -0.0407" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1113 0.0 -0.0474" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
