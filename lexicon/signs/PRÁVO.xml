<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PRÁVO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'právo'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M531x530S11520515x470S11528471x470S22b24492x500S2fb00493x482S22e04514x504S22e14470x503">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.0891 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0891 0.0 -0.09" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.09" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.0891 0.0 -0.09" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.09" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
