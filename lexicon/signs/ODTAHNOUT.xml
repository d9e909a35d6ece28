<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ODTAHNOUT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'odtahnout B (obecně)'; (obecně)" hands="one" license="CC BY-SA 3.0" fsw="M550x519S20330535x501S20350500x502S26702501x482S26712451x503S2fb01473x486">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.1186 0.0 0.0034" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="392">
    <place hand="P" location="neutral" offset="0.0214 0.0 0.0034" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="392" hold="200">
    <place hand="P" location="neutral" offset="0.1614 0.0 0.0034" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
