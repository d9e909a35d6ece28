<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SZ2" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'sz2'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M529x524S12b10499x509S12b18472x487S22114503x499S22114473x476">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="flat-O"/>
    <handshape hand="L" name="flat-O"/>
    <place hand="P" location="neutral" offset="-0.0315 0.0 -0.0746" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0315 0.0 0.0746" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
