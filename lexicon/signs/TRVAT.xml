<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TRVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'trvat'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M544x514S15d48456x486S15440481x489S2930a503x495">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.0163 0.0 -0.0068" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0163 0.0 0.0068" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.0613 0.0 0.0247" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="-0.1063 0.0 -0.0068" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
