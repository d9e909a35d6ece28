<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MAGNETOFON" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'magnetofon'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M538x527S10a20508x501S10a28466x501S2e508515x473S2e518462x473">
  <keyframe time="350">
    <handshape hand="P" name="1-curved"/>
    <handshape hand="L" name="1-curved"/>
    <place hand="P" location="neutral" offset="-0.084 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.084 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.059 0.0 0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.109 0.0 0.025" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.034 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.134 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.059 0.0 -0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.109 0.0 -0.025" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.084 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.084 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.059 0.0 0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.109 0.0 0.025" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.034 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.134 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.059 0.0 -0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.109 0.0 -0.025" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.084 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.084 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
