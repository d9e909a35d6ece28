<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="REÁLNÝ-ČAS" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'reálný čas v2'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M534x559S14c04508x441S14c0c469x443S22134466x479S22134466x484S22134502x478S22134502x483S22a24494x460S15d39466x535S1ce50477x529S21100500x545">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0318 0.0 0.2974" palm="back" fingers="down"/>
    <place hand="L" location="neutral" offset="-0.0817 0.0 0.2974" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.1289 0.0 0.2542" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0154 0.0 0.2406" palm="up" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
