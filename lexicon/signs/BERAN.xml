<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BERAN" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'beran'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M556x518S35000482x483S20320521x481S20320464x481S2eb00541x476S2eb10447x477">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.1332 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.4722" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0432 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.3822" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1332 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.4722" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0432 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.3822" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1332 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.4722" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0432 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.3822" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1332 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.4722" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0432 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0882 0.102 0.3822" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.1332 0.102 0.4272" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
