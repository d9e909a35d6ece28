<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NOVÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'nový'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M520x535S15d48480x496S22a00503x465S20e00503x486S18032505x505">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="up" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0163 0.0 0.0127" palm="up" fingers="left"/>
  </keyframe>
</keyframes>
