<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SCHVALOVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'schvalovat B'; not played: face symbols; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M544x625S30c00482x489S30350495x477S11511512x494S11518465x514S2df0c523x526S2df14465x548S22b04512x541S22b14480x562S11550518x574S11530476x595">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.1061 0.102 0.3391" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.1264 0.102 0.1934" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1511 0.147 0.3391" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0814 0.147 0.1934" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1961 0.102 0.3391" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0364 0.102 0.1934" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1511 0.057 0.3391" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0814 0.057 0.1934" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.1061 0.102 0.3391" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.1264 0.102 0.1934" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1061 0.102 0.2491" palm="up" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1264 0.102 0.1034" palm="right" fingers="up"/>
  </keyframe>
</keyframes>
