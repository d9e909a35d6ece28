<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZODPOVĚDNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'zodpovědný B'; not played: face symbols; touch: the hand turned to reach the neck; two hands, mirrored; edited by hand after the import: the U's fingertips touch the neck, the left U's pads the stomach, and the right 5 opens at the stomach, where it is written (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M543x643S30103482x477S11501494x518S11509482x576S11501494x576S20500487x523S20600477x562S25504502x549S30004482x488S14c50504x612S14c58473x612S26506528x623S26512458x623S21400470x598">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neck" palm="back" fingers="up" contact="fingertip"/>
    <place hand="L" location="stomach" palm="back" fingers="-0.707106781187 0.0 0.707106781187" contact="pad"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neck" offset="0.0 -0.0474 -0.1" palm="back" fingers="up"/>
    <place hand="L" location="stomach" offset="0.0071 0.018 -0.0071" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <handshape hand="P" name="5"/>
    <place hand="P" location="stomach" offset="-0.0571 -0.012 -0.0071" palm="down" fingers="forward"/>
    <place hand="L" location="stomach" palm="back" fingers="-0.707106781187 0.0 0.707106781187" contact="pad"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="L" name="5"/>
    <place hand="L" location="stomach" offset="0.0571 -0.012 -0.0071" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
