<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VŠECHNO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'všechno'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M535x549S14c21500x451S14c29478x451S28914466x479S2890c520x480S18529476x510S18521501x513S20500496x538" variants="-=M518x524S14c50494x493S2e80a482x476">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.0233 0.0 0.1949" palm="forward" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0267 0.0 0.1949" palm="forward" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="227">
    <place hand="P" location="neutral" offset="-0.0343 0.0 0.1499" palm="forward" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0051 0.0 0.1499" palm="forward" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="227" hold="200">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0163 0.0 0.1049" palm="forward" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0129 0.0 0.1049" palm="forward" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
