<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="URAGÁN" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'uragán'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M530x597S2540c497x547S2e906490x536S10000475x551S31900482x483S34600482x483S33712480x499S33716510x499">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="0.1786 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1336 0.0 -0.1431" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0886 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1336 0.0 -0.0531" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1786 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1336 0.0 -0.1431" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0886 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1336 0.0 -0.0531" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1786 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1336 0.0 -0.1431" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0886 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1336 0.0 -0.0531" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1786 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.1086 0.0 -0.0281" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.1786 0.0 0.0419" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.2486 0.0 -0.0281" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318" hold="200">
    <place hand="P" location="neutral" offset="0.1786 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
