<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BEZDRÁTOVÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="L" note="SignWriting 'bezdrátový'; not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M533x639S26607511x592S1d518471x610S33500476x482S23602487x521S1d510490x605S15d10509x510">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="0.0283 0.0 -0.2371" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.031 0.0 -0.2524" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0035 -0.0318 -0.2371" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0415 -0.0318 -0.2371" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0035 -0.0318 -0.2371" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.0415 -0.0318 -0.2371" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0035 -0.0318 -0.2371" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.0415 -0.0318 -0.2371" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
