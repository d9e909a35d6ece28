<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČERNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'černý'" hands="one" license="CC BY-SA 3.0" fsw="M544x542S2ff00482x482S28803512x518S15d00525x487S15d02483x523S2f710527x531">
  <keyframe time="245">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.1738 0.0 0.3391" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="132">
    <place hand="P" location="neutral" offset="-0.1632 0.0 0.3144" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="132" hold="200">
    <place hand="P" location="neutral" offset="-0.1384 0.0 0.3037" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
