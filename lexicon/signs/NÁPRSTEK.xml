<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NÁPRSTEK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'náprstek'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M533x526S10019485x496S1f040504x492S22a03496x474S2f900488x492S20700467x483">
  <keyframe time="438">
    <handshape hand="P" name="G"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="288" hold="200">
    <place hand="P" location="neutral" offset="0.0175 0.0 0.0036" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
