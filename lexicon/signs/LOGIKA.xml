<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="LOGIKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'logika'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M566x644S30007482x482S20800475x572S2e201539x516S20800504x606S10011520x491S20800493x527S1ce20495x533S1ce28462x579S1ce20506x614S1ce00480x533S1ce08476x578S1ce00490x613">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="0.0114 0.0 0.0002" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 0.0002" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="305">
    <place hand="P" location="neutral" offset="-0.1149 0.0 0.2984" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0281 0.0 -0.2912" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.1308 -0.0477 0.2984" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0831 -0.0318 0.2984" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" offset="-0.0831 -0.0636 0.2984" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
