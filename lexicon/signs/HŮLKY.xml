<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HŮLKY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'hůlky (pohyb)'; (pohyb); not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M560x530S20348460x509S20340526x509S36d00479x470S36d00480x526S2ea00545x504S2ea18441x504">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.1637 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1637 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1387 0.0 0.025" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1887 0.0 0.025" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1137 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2137 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1387 0.0 -0.025" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1887 0.0 -0.025" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1637 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1637 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1387 0.0 0.025" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1887 0.0 0.025" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1137 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2137 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1387 0.0 -0.025" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1887 0.0 -0.025" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.1637 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1637 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
