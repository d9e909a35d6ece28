<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VZTAH" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'vztah A'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M559x550S14c20536x519S14c09441x451S1ce20495x489S1ce09475x484S20800495x467S2fb04479x528S26501515x520S26515460x479">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.0139 0.0 0.0009" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.036 0.0 0.0009" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="-0.2325 -0.0354 -0.2347" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2104 0.0354 0.2364" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
