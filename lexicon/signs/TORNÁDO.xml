<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TORNÁDO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'tornádo'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M570x641S2540c497x547S2e906490x536S10000475x551S31900482x483S34600482x483S2d806536x574S10000520x611S2f000518x587S2fb05540x608S33716510x499S33712480x499">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="0.1525 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1075 0.0 0.1583" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0625 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1075 0.0 0.2483" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1525 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1075 0.0 0.1583" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0625 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1075 0.0 0.2483" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1525 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1075 0.0 0.1583" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0625 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1075 0.0 0.2483" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1525 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.0825 0.0 0.2733" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.1525 0.0 0.3433" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.2225 0.0 0.2733" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="318">
    <place hand="P" location="neutral" offset="0.1525 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0825 -0.049 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.0125 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0125 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0125 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="0.0125 0.0 0.2033" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
