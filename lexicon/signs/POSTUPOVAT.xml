<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="POSTUPOVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'postupovat'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M531x534S11559469x509S11551488x509S20500493x500S22a07504x495S22a17488x485S22a07518x482S20500506x482S22a17501x469S20500520x467">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0398 0.0 0.0354" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.031 0.0 0.0354" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0752 0.0 0.0708" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0664 0.0 0.0708" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
