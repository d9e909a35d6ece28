<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="10." source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '10. (pořadí) B'; (pořadí); two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x526S14c18474x495S14c10504x495S26927493x474">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0417 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0417 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.0417 0.0 0.0" palm="left" fingers="-0.44172610429955855 -0.44172610429955855 0.7808688094428353"/>
    <place hand="L" location="neutral" offset="0.0417 0.0 0.0" palm="right" fingers="-0.44172610429955855 -0.44172610429955855 0.7808688094428353"/>
  </keyframe>
</keyframes>
