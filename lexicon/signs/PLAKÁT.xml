<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PLAKÁT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'plakát A'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M573x575S32106482x483S1f540549x511S1f548518x509S2fa00560x504S2fa00530x502S2fa00562x568S2fa00529x568S2ad03551x540S2ad13518x539">
  <keyframe time="612">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="thumb"/>
    <place hand="P" location="neutral" offset="-0.3229 0.0 0.1934" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.2328 0.102 0.2069" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="418">
    <place hand="P" location="neutral" offset="-0.3134 0.0 0.1393" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.2233 0.102 0.1528" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="418" hold="200">
    <place hand="P" location="neutral" offset="-0.2593 0.0 0.1298" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.1692 0.102 0.1433" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
