<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BUNDA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'bunda B'; not played: body symbols; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M555x527S36d00479x474S20300540x489S20302449x490S2d500510x483S2d518461x509S20500489x502S20300495x512S20300499x499">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.2999 0.0 0.0576" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="-0.2824 -0.025 0.0576" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="-0.2999 -0.05 0.0576" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="-0.2824 -0.075 0.0576" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="195" hold="200">
    <place hand="P" location="neutral" offset="-0.2999 -0.1 0.0576" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
