<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZOUFALÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'zoufalý A'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x580S35b04482x483S14c38473x533S14c30503x533S2e852483x564">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.0206" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0417 0.0 0.0206" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0001 0.0 -0.0244" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0867 0.0 -0.0244" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0451 0.0 -0.0694" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0417 0.0 -0.0694" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0901 0.0 -0.0244" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0033 0.0 -0.0244" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.0206" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0417 0.0 0.0206" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
