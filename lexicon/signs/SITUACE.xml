<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SITUACE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'situace'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M536x518S15d48465x489S1ce40484x483S21100504x499S2ea00521x493">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0155 0.0 0.0402" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0152" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0155 0.0 -0.0098" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0095 0.0 0.0152" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0155 0.0 0.0402" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0152" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0155 0.0 -0.0098" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.0095 0.0 0.0152" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
