<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZNIČENÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="M" note="SignWriting 'zničení'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M556x534S14c50532x482S14c38444x484S20330493x495S20350484x483S2d600514x466S2d614460x521S21100508x482">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.0114 0.0 -0.0068" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0385 0.0 -0.0068" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.2203 -0.045 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1932 0.045 -0.0136" palm="up" fingers="forward"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.2518 -0.09 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2247 0.09 -0.0136" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
