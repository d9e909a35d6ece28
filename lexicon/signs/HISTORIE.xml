<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HISTORIE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'historie'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M561x557S2ff00482x482S11511521x527S11519507x530S20600539x523S26a04518x506">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.1547 0.0 0.0578" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.2046 0.0 0.0578" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1671 0.09 0.068" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1671 0.0 0.068" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1671 0.09 0.068" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
