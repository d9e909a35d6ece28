<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BANKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'banka A'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M550x517S1ed40500x483S1ed48473x483S23b04531x493S23b1c450x496">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.0315 0.0 -0.0017" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 0.0017" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="-0.049 0.0 -0.0267" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.014 0.0 -0.0233" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="195" hold="200">
    <place hand="P" location="neutral" offset="-0.0315 0.0 -0.0517" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 -0.0483" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
