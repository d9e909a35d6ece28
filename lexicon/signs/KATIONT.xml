<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KATIONT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="M" note="SignWriting 'kationt'; not played: face symbols; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M522x587S1001a484x563S10010494x557S20600500x545S34c00482x483">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.0233 0.0 -0.1336" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.0267 0.0 -0.1336" palm="down" fingers="right"/>
  </keyframe>
</keyframes>
