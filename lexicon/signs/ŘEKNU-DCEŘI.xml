<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŘEKNU-DCEŘI" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'řeknu_dceři'; not played: body symbols, face symbols; touch: not near the body; not placed" hands="one" license="CC BY-SA 3.0" fsw="L521x591S30b00483x479S15a57451x568S36d00479x518S18551464x558S20600444x556">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <place hand="P" location="neutral" offset="0.1605 0.0 -0.1084" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="371" hold="200">
    <handshape hand="P" name="bent-B"/>
    <place hand="P" location="neutral" offset="0.2192 0.0 -0.1388" palm="down" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
