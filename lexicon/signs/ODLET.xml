<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ODLET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'odlet'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M518x538S15d38483x510S19a50490x518S21100496x495S2c600491x463">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0081" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="195" hold="200">
    <place hand="P" location="neutral" offset="0.021 0.0 0.0331" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
