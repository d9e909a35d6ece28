<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DEKLARATIVNÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'deklarativní'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M548x516S1000a452x497S15310496x488S26606518x491S22132487x484">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0136" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0654 0.0 -0.0136" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1554 0.0 0.0136" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
