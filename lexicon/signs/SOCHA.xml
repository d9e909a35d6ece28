<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SOCHA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'socha'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M531x537S1f540515x463S1f548471x464S2930c517x495S29314470x496">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="thumb"/>
    <place hand="P" location="neutral" offset="-0.0891 0.0 0.0034" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.0034" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.1206 0.0 -0.0416" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0576 0.0 -0.0484" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="-0.0891 0.0 -0.0866" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.0934" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
