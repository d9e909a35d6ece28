<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="GARÁŽ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'garáž'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M544x563S20350522x513S20358462x513S22b14468x533S22b04514x533S22b04528x533S22b14454x533S34c00482x483">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.1399 0.102 0.2103" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1467 0.0 0.2103" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.1399 0.102 0.1203" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1467 0.0 0.1203" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.1399 0.102 0.0303" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1467 0.0 0.0303" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
