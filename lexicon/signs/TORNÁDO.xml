<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TORNÁDO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'tornádo'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M570x641S2540c497x547S2e906490x536S10000475x551S31900482x483S34600482x483S2d806536x574S10000520x611S2f000518x587S2fb05540x608S33716510x499S33712480x499">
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
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.1786 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.1086 -0.049 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0386 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0386 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0386 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="0.0386 0.0 -0.0981" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
