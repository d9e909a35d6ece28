<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VYHLÁŠKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source Morava" confidence="L" note="SignWriting 'vyhláška'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M563x522S33b00482x482S18500508x504S18508467x504S2d610448x492S2d608520x491S18520538x506S18528437x507">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0756 0.102 0.2612" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0823 0.102 0.2612" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.0441 0.057 0.2612" palm="back" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1138 0.057 0.2612" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="-0.0756 0.012 0.2612" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0823 0.012 0.2612" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
