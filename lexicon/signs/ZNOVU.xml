<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZNOVU" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'znovu A'" hands="one" license="CC BY-SA 3.0" fsw="M528x524S19a50500x476S1f730473x481S2a20c484x496">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neutral" offset="-0.1068 0.0 0.0085" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1518 0.0 -0.0365" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1968 0.0 0.0085" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1518 0.0 0.0535" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <handshape hand="P" name="A"/>
    <place hand="P" location="neutral" offset="-0.1068 0.0 0.0085" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
