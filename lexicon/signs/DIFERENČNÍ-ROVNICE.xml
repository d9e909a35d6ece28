<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DIFERENČNÍ-ROVNICE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'diferenční rovnice'" hands="one" license="CC BY-SA 3.0" fsw="M590x527S15310418x480S22242410x477S22a06436x488S18557449x484S28806461x515S15310485x477S22242478x474S22a06505x484S18557520x480S28806531x511S22242550x472S15310557x478S22a06575x483">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.2325 0.0 0.0007" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.3112 0.0 0.001" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="0.2925 0.0 0.0086" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="0.2737 0.0 0.001" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.315 0.0 0.0014" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="0.29 0.0 0.0114" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="0.265 0.0 0.0014" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.215 0.0 0.0014" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
