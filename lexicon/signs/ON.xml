<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ON" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'on'" hands="one" license="CC BY-SA 3.0" fsw="M525x524S10057476x494S26507503x485S2f900514x477" variants="-=L544x563S35600482x483S10040523x533S2d700505x517">
  <keyframe time="438">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="288" hold="200">
    <place hand="P" location="neutral" offset="-0.0354 -0.0354 0.0" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
