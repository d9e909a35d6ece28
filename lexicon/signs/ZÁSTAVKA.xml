<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZÁSTAVKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'zástavka B'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M531x529S36d00479x472S1dc40506x479S1dc48470x479S26504507x514S26514479x514S20500521x510S20500469x510">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="L"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.062 0.05 0.0" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.062 0.05 0.0" palm="right" fingers="forward"/>
  </keyframe>
</keyframes>
