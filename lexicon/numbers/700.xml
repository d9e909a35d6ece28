<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="700" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '700 A'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M529x528S14c09475x476S1dc01506x473S2df0c506x507S2df14472x507">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.04 0.0 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.04 0.0 -0.0068" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.085 0.045 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.005 0.045 -0.0068" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.13 0.0 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.05 0.0 -0.0068" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.085 -0.045 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.005 -0.045 -0.0068" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.04 0.0 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.04 0.0 -0.0068" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
