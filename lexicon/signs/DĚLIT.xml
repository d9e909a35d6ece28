<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DĚLIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'dělit (půlit)'; (půlit); two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M556x509S15452444x492S1545a531x493S26506508x495S26512483x495">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0025" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0025" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0034" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0034" palm="down" fingers="right"/>
  </keyframe>
</keyframes>
