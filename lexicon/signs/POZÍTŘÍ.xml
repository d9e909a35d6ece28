<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="POZÍTŘÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'pozítří'; brush: not near the body; not placed" hands="one" license="CC BY-SA 3.0" fsw="M556x517S30006482x482S1dc40521x480S26500542x467S20e00542x488">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <place hand="P" location="neutral" offset="-0.1637 0.0 0.3764" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.1637 -0.05 0.3764" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
