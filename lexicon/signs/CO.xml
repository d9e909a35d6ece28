<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="CO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'co'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M537x575S30100482x477S31400482x488S1ce30497x531S27102522x535">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" offset="0.0058 0.0 0.0307" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0958 0.0 0.0307" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0058 0.0 0.0307" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0958 0.0 0.0307" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0058 0.0 0.0307" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0958 0.0 0.0307" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
