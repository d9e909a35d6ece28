<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TÝM" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'tým'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M528x520S1ea41500x480S1ea49473x481S2eb52485x504">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.0315 0.0 0.0034" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 -0.0034" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0135 0.0 -0.0416" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0765 0.0 -0.0484" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0315 0.0 -0.0866" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 -0.0934" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0765 0.0 -0.0416" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0135 0.0 -0.0484" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0315 0.0 0.0034" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 -0.0034" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0135 0.0 -0.0416" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0765 0.0 -0.0484" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0315 0.0 -0.0866" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 -0.0934" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0765 0.0 -0.0416" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0135 0.0 -0.0484" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0315 0.0 0.0034" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 -0.0034" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
