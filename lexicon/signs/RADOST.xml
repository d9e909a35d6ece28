<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="RADOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'radost'; not played: body symbols, face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M521x603S15d02487x525S36d00479x519S33e00481x482S23624480x586S15d0a488x546S21100493x570">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0114 0.0 0.0341" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 0.0341" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0114 0.0 0.0153" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 0.0529" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0114 0.0 0.1053" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 -0.0371" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0114 0.0 0.0153" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 0.0529" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0114 0.0 0.1053" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 -0.0371" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0114 0.0 0.0153" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 0.0529" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
