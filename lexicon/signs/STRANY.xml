<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="STRANY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting '(svět) strany'; (svět); two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M522x518S15a1a478x496S15a10486x491S20600500x483">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="B"/>
    <handshape hand="L" name="B"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
</keyframes>
