<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="LOUPAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'loupat B (ovoce)'; (ovoce); not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M542x599S15436480x584S1c551487x558S26b05514x556S35700482x483S33b10493x508">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.0831 0.0 -0.2057" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0831 0.0 -0.2057" palm="up" fingers="-0.9404965059030871 0.3398033584061293 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0831 0.0 -0.2057" palm="up" fingers="right"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="0.0831 0.0 -0.2057" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
