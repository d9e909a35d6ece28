<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PLATIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'platit B (někomu)'; (někomu); two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M532x523S26507519x478S15d39468x500S20e00505x492S1ea41481x499">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0279 -0.0354 0.0102" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
