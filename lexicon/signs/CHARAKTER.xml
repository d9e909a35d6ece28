<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="CHARAKTER" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'charakter'; not played: body symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M553x547S36d00479x454S1dc1f475x460S20600458x466S1ed26534x483S22b04534x517">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="L"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="forward" fingers="right"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="-0.707106781187 0.0 0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.123 0.0 -0.173" palm="forward" fingers="right"/>
  </keyframe>
</keyframes>
