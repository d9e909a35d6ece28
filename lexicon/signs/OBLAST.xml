<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OBLAST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'oblast'" hands="one" license="CC BY-SA 3.0" fsw="M528x518S14c20473x482S2e400499x485">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 0.045" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 -0.045" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
