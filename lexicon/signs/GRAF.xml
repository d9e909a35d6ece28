<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="GRAF" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'graf'" hands="one" license="CC BY-SA 3.0" fsw="M523x525S10050477x495S22c06481x482S22c04502x474">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="392">
    <place hand="P" location="neutral" offset="-0.14 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="392" hold="200">
    <place hand="P" location="neutral" offset="-0.14 0.0 -0.14" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
