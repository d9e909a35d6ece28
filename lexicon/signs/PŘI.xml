<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘI" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'při B'" hands="one" license="CC BY-SA 3.0" fsw="M533x527S1ee26511x479S1f426467x478S2880e489x515S22204517x474">
  <keyframe time="350">
    <handshape hand="P" name="G"/>
    <place hand="P" location="neutral" offset="-0.161 0.0 0.0017" palm="forward" fingers="right"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="-0.136 0.0 -0.0083" palm="forward" fingers="right"/>
  </keyframe>
  <keyframe time="188" hold="200">
    <place hand="P" location="neutral" offset="-0.111 0.0 0.0017" palm="forward" fingers="right"/>
  </keyframe>
</keyframes>
