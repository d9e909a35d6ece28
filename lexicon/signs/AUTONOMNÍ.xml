<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="AUTONOMNÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'autonomní'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M548x574S1ea50501x426S1ea58477x426S22b13466x451S22b05510x450S2fb04498x568S22a16460x548S16d10500x539S16d18481x543S20700488x520S22a02526x543S16050536x467S16058451x467">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="0.0199 0.0 0.3592" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.03 0.0 0.3592" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.09 0.0 0.2956" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0799 0.0 0.2956" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.04 0.0 0.2956" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0299 0.0 0.2956" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
