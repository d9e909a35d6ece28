<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČAS" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'čas A'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M536x519S15d48465x487S1ce40485x482S20e00506x499S2eb00521x487">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0569" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0119" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0331" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0129 0.0 0.0119" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0569" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0119" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.0331" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0129 0.0 0.0119" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
