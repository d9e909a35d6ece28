<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SCHODY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'schody'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M535x533S11559465x508S11551484x508S22a07511x499S22a07522x487S22a17489x481S22a17500x468S20500493x498S20500504x488S20500514x477">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0398 0.0 0.0354" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.031 0.0 0.0354" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0752 0.0 0.0708" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0664 0.0 0.0708" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
