<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OBECNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'obecný'" hands="one" license="CC BY-SA 3.0" fsw="M529x537S20357472x516S16f30503x463S16f51476x500S28803484x478">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0859 0.0 -0.1581" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="188">
    <place hand="P" location="neutral" offset="0.0965 0.0 -0.1828" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="189" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.1213 0.0 -0.1935" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
