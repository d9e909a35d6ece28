<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="UKÁZAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'ukázat B'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M522x524S15d08479x477S10021492x492S20500500x480S26524488x509">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="forward" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.001 0.05 -0.0407" palm="forward" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.001 0.05 0.0407" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
