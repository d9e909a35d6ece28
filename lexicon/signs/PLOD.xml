<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PLOD" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="M" note="SignWriting 'plod (lidský) 2'; (lidský); not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M532x578S36d00479x422S36d00480x472S15d32468x449S15d3a505x439S37806494x461S37806473x452S27126451x439S1ed26495x544S2f900496x573">
  <keyframe time="438">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0363 0.0 0.1988" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0137 0.0 0.2666" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="378">
    <place hand="P" location="neutral" offset="0.0363 0.0 0.1988" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0137 0.0 0.2666" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="378">
    <place hand="P" location="neutral" offset="0.0363 0.0 0.1988" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0137 0.0 0.2666" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="378">
    <place hand="P" location="neutral" offset="0.0363 0.0 0.1988" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0137 0.0 0.2666" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="378">
    <place hand="P" location="neutral" offset="0.0363 0.0 0.1988" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0137 0.0 0.2666" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="378" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.0363 0.0 0.1988" palm="forward" fingers="right"/>
    <place hand="L" location="neutral" offset="-0.0137 0.0 0.2666" palm="up" fingers="right"/>
  </keyframe>
</keyframes>
