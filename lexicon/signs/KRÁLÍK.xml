<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KRÁLÍK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'králík A'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M531x518S30001482x483S30007482x483S11520513x458S11528475x458S22124509x446S22124469x447">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.0789 0.102 0.5289" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0586 0.102 0.5289" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
