<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŘÍDIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'řídit'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M529x537S20340502x491S20348482x478S26d08502x463S26d10472x498S2fc00492x526" variants="C=M527x526S20359474x502S1d451482x485S20500494x515S26627505x475">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.0078 0.0 -0.0441" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0078 0.0 0.0441" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0078 0.0 -0.0441" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0078 0.0 0.0441" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0078 0.0 -0.0441" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0078 0.0 0.0441" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.0078 0.0 -0.0441" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0078 0.0 0.0441" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
