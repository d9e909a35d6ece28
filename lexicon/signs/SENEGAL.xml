<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SENEGAL" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'Senegal'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M548x579S36d00475x422S36d00484x518S20303492x434S20302476x464S20304500x529S20302517x562S37704507x449S37707453x468S37706492x569S37705514x536S22a03502x455S22a13464x478S22a05484x532S22a15535x565">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0136 0.0 0.4134" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.049 0.0 0.378" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.0844 0.0 0.3426" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.049 0.0 0.3072" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0136 0.0 0.2718" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
