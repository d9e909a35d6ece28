<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MIXÉR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'mixér'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M525x576S1df00504x528S32a10479x483S33950516x508S2ea06500x561S2f720485x560">
  <keyframe time="245">
    <handshape hand="P" name="L"/>
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.0578" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0701 0.0 0.0828" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.1078" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0201 0.0 0.0828" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.0578" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0701 0.0 0.0828" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.1078" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143">
    <place hand="P" location="neutral" offset="-0.0201 0.0 0.0828" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="143" hold="200">
    <place hand="P" location="neutral" offset="-0.0451 0.0 0.0578" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
