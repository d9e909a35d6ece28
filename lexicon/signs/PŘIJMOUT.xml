<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PŘIJMOUT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'přijmout'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M539x540S14c58481x459S14c50515x471S20350484x525S26623481x493S20350461x521">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.1569 0.0 0.1288" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0464 0.0 0.2101" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0933 0.0636 0.1288" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0172 0.0636 0.2101" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
