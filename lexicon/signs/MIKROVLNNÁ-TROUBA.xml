<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MIKROVLNNÁ-TROUBA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'mikrovlnná trouba'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M537x578S10000513x530S2eb06505x563S33c00482x483">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.0409" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1239 0.0 0.0859" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.1309" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0339 0.0 0.0859" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.0409" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1239 0.0 0.0859" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.1309" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0339 0.0 0.0859" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0789 0.0 0.0409" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
