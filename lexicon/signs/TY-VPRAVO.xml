<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TY-VPRAVO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'ty_vpravo'" hands="one" license="CC BY-SA 3.0" fsw="M510x515S10027489x485">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="forward" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
