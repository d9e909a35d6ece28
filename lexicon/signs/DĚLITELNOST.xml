<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DĚLITELNOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'dělitelnost'; not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M554x558S15a18481x418S10042498x428S20600489x384S26504494x401S36500482x483S1ce20505x528S15a18479x529S26906536x534">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.0267 0.0 0.3702" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0233 0.0 0.3702" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="420">
    <place hand="P" location="neutral" offset="-0.0264 0.05 0.3567" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0434 0.0 -0.3685" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" offset="-0.0264 0.05 0.3567" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
