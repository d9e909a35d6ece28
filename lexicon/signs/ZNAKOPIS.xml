<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZNAKOPIS" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'znakopis'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M529x539S14c40472x463S14c48504x462S14c30505x508S14c58471x508S22a24494x495">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.1508" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.1576" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.1008" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.1076" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
