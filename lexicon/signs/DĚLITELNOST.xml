<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DĚLITELNOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'dělitelnost'; not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M554x558S15a18481x418S10042498x428S20600489x384S26504494x401S36500482x483S1ce20505x528S15a18479x529S26906536x534">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.025 0.0765 0.5975" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0765 0.5975" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="420">
    <place hand="P" location="neutral" offset="-0.0211 0.114 0.5873" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0417 0.0 0.0579" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" offset="-0.0211 0.114 0.5873" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
