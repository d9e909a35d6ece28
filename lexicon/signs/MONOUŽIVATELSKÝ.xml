<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MONOUŽIVATELSKÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'monouživatelský'; not played: body symbols, face symbols; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M564x702S1f502493x504S33b00483x482S20500517x508S36d00479x571S1dc10505x585S1dc18469x585S20e00493x591S22f20488x576S1ed26545x641S22b04544x672">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="L"/>
    <place hand="P" location="chin" palm="back" fingers="left" contact="fist"/>
    <place hand="L" location="neutral" offset="0.0567 0.0 -0.254" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="chin" offset="-0.035 -0.035 0.09" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0756 0.0 -0.2487" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="chin" offset="-0.035 -0.035 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0567 0.0 -0.254" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="chin" offset="-0.035 -0.035 0.09" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0756 0.0 -0.2487" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="chin" offset="-0.035 -0.035 0.0" palm="forward" fingers="right"/>
  </keyframe>
</keyframes>
