<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SPÁLIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'spálit'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M528x525S1ea49473x506S1ea41495x501S20e00486x495S28908513x475">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="-0.707106781187 0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="227">
    <place hand="P" location="neutral" offset="0.0034 0.0 0.0619" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="227" hold="200">
    <place hand="P" location="neutral" offset="-0.0146 0.0 0.1069" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
