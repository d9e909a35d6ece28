<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ODKUD" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'odkud D'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M545x538S1ee30515x466S1ee38459x464S1f430516x523S1f438456x522S2b714460x495S2b705523x492S22204521x462S22204466x463">
  <keyframe time="350">
    <handshape hand="P" name="G"/>
    <handshape hand="L" name="G"/>
    <place hand="P" location="neutral" offset="-0.1264 0.0 0.1762" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.1898" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="-0.1565 0.0 0.1709" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1157 0.0 0.1648" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="195" hold="200">
    <place hand="P" location="neutral" offset="-0.1618 0.0 0.1408" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1332 0.0 0.1398" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
