<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZÁPLAVA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'záplava'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M552x538S14c58466x507S14c50511x507S22b00515x474S22b10470x474S26606522x462S26612449x462">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0925 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0925 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0925 0.0 0.09" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0925 0.0 0.09" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1825 0.0 0.09" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1825 0.0 0.09" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
