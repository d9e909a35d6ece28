<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŘETĚZ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'řetěz'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M569x530S1ce10453x470S1ce30432x471S1ce18479x470S1ce38500x470S1ce30526x470S1ce10547x470S26806471x514">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="0.1837 0.0 0.0011" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1337 0.0 0.0011" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <place hand="P" location="neutral" offset="0.0125 0.0 0.0011" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="-0.0374 0.0 0.0011" palm="up" fingers="forward"/>
  </keyframe>
</keyframes>
