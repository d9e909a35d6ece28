<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DĚRAVÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'děravý B'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M533x524S1ce48487x476S1f540496x500S20700468x490S22214512x502" variants="C=M554x528S36d00479x473S10a03506x490S2e301531x505">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
