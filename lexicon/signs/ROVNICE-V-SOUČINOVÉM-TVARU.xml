<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ROVNICE-V-SOUČINOVÉM-TVARU" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'rovnice v součinovém tvaru'; two hands, independent; two hands, mirrored; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="L524x508S11502476x493S26506509x493 L524x545S15d48475x462S1ed10498x471S20500495x455S15d18475x518S1ed40498x526S20500497x509 L536x532S10058465x468S10050521x469S2a212464x503S2a20a515x502 L538x514S15d18461x487S10012475x499S2c300512x491 L536x532S10058465x468S10050521x469S2a212464x503S2a20a515x502 L524x508S11502476x493S26506509x493 L508x508S17610492x492">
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
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.1298 0.0 -0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1748 0.0 0.0416" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1748 0.0 -0.0416" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1298 0.0 0.0866" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 -0.0866" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0848 0.0 0.0416" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0848 0.0 -0.0416" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.1298 0.0 -0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.0044 0.0 -0.0203" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0044 0.0 0.0203" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0406 0.0 0.0247" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0544 0.0 -0.0203" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0406 0.0 -0.0653" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0044 0.0 -0.0203" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.1298 0.0 -0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1748 0.0 0.0416" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1748 0.0 -0.0416" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1298 0.0 0.0866" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 -0.0866" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0848 0.0 0.0416" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0848 0.0 -0.0416" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.1298 0.0 -0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.05 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="350" hold="200">
    <handshape hand="P" name="O"/>
    <place hand="P" location="neutral" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
