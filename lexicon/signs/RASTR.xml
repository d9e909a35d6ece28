<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="RASTR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'rastr'" hands="one" license="CC BY-SA 3.0" fsw="M529x533S14420472x467S2330a471x503S14422498x501">
  <keyframe time="350">
    <handshape hand="P" name="4"/>
    <place hand="P" location="neutral" offset="0.1034 0.0 0.1" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="0.0809 0.0 0.1225" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0584 0.0 0.0775" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0359 0.0 0.1225" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="0.0134 0.0 0.1" palm="forward" fingers="left"/>
  </keyframe>
</keyframes>
