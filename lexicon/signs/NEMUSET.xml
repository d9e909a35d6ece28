<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NEMUSET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'nemuset'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M542x608S2fb04517x602S10010506x542S22e04506x579S22b04526x568S2f700528x552S30126482x476S30e00482x489">
  <keyframe time="245">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="-0.0281 0.0 -0.0438" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" offset="-0.0281 0.0 -0.0438" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="211" hold="200">
    <place hand="P" location="neutral" offset="-0.0281 0.0 -0.1338" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
