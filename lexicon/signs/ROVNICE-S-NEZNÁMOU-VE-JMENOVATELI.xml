<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ROVNICE-S-NEZNÁMOU-VE-JMENOVATELI" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'rovnice s neznámou ve jmenovateli'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="L524x508S11502476x493S26506509x493 L524x545S15d48475x462S1ed10498x471S20500495x455S15d18475x518S1ed40498x526S20500497x509 L532x508S10012467x492S26606502x492 L515x521S10c12487x478S22a03484x506S22a03502x507 L513x552S11520492x448S11530490x522S2a00a487x491 L510x519S1ed26491x481S2f900493x514">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.05 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.188" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.188" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <place hand="P" location="neutral" offset="-0.0281 0.0 -0.2034" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0281 0.0 -0.1729" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.09 0.0 0.0" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="1-hinge"/>
    <place hand="P" location="neutral" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.0354 0.0 -0.0354" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="0.0708 0.0 -0.0708" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" offset="-0.0068 0.0 0.2508" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.0193 0.0 0.2633" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.0318 0.0 0.2383" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.0443 0.0 0.2633" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172" hold="200">
    <place hand="P" location="neutral" offset="-0.0568 0.0 0.2508" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="438" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" palm="forward" fingers="right"/>
  </keyframe>
</keyframes>
