<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PROFESOR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'profesor'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M535x578S2ff00482x482S1dc20511x496S1dc28465x496S1dc0c467x548S1dc04510x548S22a24493x529">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="L"/>
    <place hand="P" location="neutral" offset="-0.0959 0.102 0.2679" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0959 0.102 0.2679" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0959 0.102 0.2179" palm="back" fingers="down"/>
    <place hand="L" location="neutral" offset="0.0959 0.102 0.2179" palm="back" fingers="down"/>
  </keyframe>
</keyframes>
