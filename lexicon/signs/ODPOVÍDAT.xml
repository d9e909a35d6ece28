<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ODPOVÍDAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'odpovídat (někomu)'; (někomu); two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M525x526S1150a476x505S11501499x499S20500492x489S26600509x475">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0095 -0.09 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
