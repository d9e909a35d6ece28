<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VADIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'vadit'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M527x525S10059474x477S10051497x476S20e00495x494S23404484x511">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.0866" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0179 0.0 0.0034" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.0866" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0179 0.0 0.0034" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.0866" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
