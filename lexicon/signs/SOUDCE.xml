<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SOUDCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'soudce B'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M537x529S36d00479x472S11501503x487S11509474x486S21100494x515S22a13466x508S22a05524x510">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0737 0.0 -0.0388" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0737 0.0 -0.032" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
