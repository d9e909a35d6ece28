<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŽÁDAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'žádat'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M534x526S14e00507x475S14e08466x476S22f04509x510S22f14469x512">
  <keyframe time="350">
    <handshape hand="P" name="claw"/>
    <handshape hand="L" name="claw"/>
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 -0.0034" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0789 0.0 -0.0866" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 -0.0934" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.0034" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 -0.0034" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0789 0.0 -0.0866" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 -0.0934" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
