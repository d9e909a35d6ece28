<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VNÍMAT-ZVUK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'vnímat_zvuk'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M554x520S33000476x482S17e16539x495S17e1e446x497S26502526x492S26516460x493S21700540x488S21700454x490">
  <keyframe time="350">
    <handshape hand="P" name="flat-O"/>
    <handshape hand="L" name="flat-O"/>
    <place hand="P" location="neutral" offset="-0.2518 0.0 0.3018" palm="up" fingers="right"/>
    <place hand="L" location="neutral" offset="0.2586 0.0 0.2883" palm="up" fingers="left"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.2018 0.0 0.3018" palm="up" fingers="right"/>
    <place hand="L" location="neutral" offset="0.2086 0.0 0.2883" palm="up" fingers="left"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="-0.2018 0.0 0.3018" palm="up" fingers="right"/>
    <place hand="L" location="neutral" offset="0.2086 0.0 0.2883" palm="up" fingers="left"/>
  </keyframe>
</keyframes>
