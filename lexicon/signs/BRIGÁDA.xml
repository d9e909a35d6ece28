<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BRIGÁDA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'brigáda A'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M534x535S36d00479x466S14c02489x484S14c0a488x512S26500474x487S26510520x515S2f900521x506S2f900474x478" variants="B=M555x520S36d00479x481S14e02506x495S14e0a466x495S26500541x499S26510448x498S2f900541x490S2f900449x490">
  <keyframe time="547">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0949" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0949" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="359" hold="200">
    <place hand="P" location="neutral" offset="0.025 -0.05 0.0949" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 -0.05 -0.0949" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
