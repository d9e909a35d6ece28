<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DATOVÝ-PROUD" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'datový proud'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M533x587S14c39481x445S14c51478x413S20600511x441S14410508x539S14418470x538S2fb04496x581S26c10467x515S26c08506x513">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.0495 0.0 0.3787" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0004 0.0 0.3787" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0495 -0.09 0.4888" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0004 -0.09 0.2686" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0495 0.0 0.4888" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0004 0.0 0.2686" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="4"/>
    <handshape hand="L" name="4"/>
    <place hand="P" location="neutral" offset="0.0495 -0.09 0.4888" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.0004 -0.09 0.2686" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
