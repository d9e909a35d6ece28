<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="AGREGACE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'agregace'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M557x571S15d48467x429S11502490x441S20e00494x461S26c00487x475S16002530x538S1600a442x559S20300489x554S20300492x538S22a02511x538S22a26472x557">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.06 0.0 0.4903" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.01 0.0 0.4903" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0001 -0.09 0.4699" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0199 0.0 0.5106" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0001 0.0 0.4699" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0001 -0.09 0.4699" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="0.0501 -0.09 0.4699" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0001 -0.09 0.4699" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
