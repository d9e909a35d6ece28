<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KOPÍROVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'kopírovat B'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M577x575S33c00482x483S30c30489x489S12820461x537S12828428x537S2f700446x568S26606489x540S26616489x556S12820554x537S12828524x537S2f700547x567">
  <keyframe time="171">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="0.2464 0.0 0.0138" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.3467 0.0 0.0138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="148" hold="200">
    <place hand="P" location="neutral" offset="0.1564 0.0 0.0138" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.2567 0.0 0.0138" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
