<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DOLE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'dole'; not played: body symbols" hands="one" license="CC BY-SA 3.0" fsw="M542x595S36d00479x570S2ff00482x483S10004527x546S22a04523x580">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="-0.1738 0.0 -0.0642" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.1738 0.0 -0.1142" palm="back" fingers="down"/>
  </keyframe>
</keyframes>
