<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DIVOKÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'divoký C'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M572x535S31400482x483S14c20531x485S14c28450x488S22f11428x481S22f07551x471S2fd00490x529">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.2281 0.0 0.3459" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2009 0.0 0.3256" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.2917 0.0 0.4095" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2645 0.0 0.3892" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.2281 0.0 0.3459" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2009 0.0 0.3256" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.2917 0.0 0.4095" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2645 0.0 0.3892" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
