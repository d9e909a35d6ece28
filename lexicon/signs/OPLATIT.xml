<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OPLATIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'oplatit'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M544x531S15d39485x508S1ea02456x486S1ea50521x470S28a06483x493S20e00495x515">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.1391 0.0 -0.0633" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.0633" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="276">
    <place hand="P" location="neutral" offset="0.1391 0.0 0.0393" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="276" hold="200">
    <place hand="P" location="neutral" offset="0.1358 0.0 0.0113" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
