<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HOUBA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'houba'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M525x517S15350506x492S15358480x492S22214504x483S22214476x483">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.0298 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0298 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
