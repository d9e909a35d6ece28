<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SYNCHRONIZOVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'synchronizovat'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M551x569S18010509x451S18018476x451S18010505x554S18018472x554S23600506x430S23614463x470S22a02536x553S22a16450x554">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.3491" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 0.3491" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.4391" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 0.2591" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.3491" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 0.3491" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.4391" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 0.2591" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.3491" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 0.3491" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.4391" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 0.2591" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0154 0.0 0.4391" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.0117 0.0 0.2591" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
