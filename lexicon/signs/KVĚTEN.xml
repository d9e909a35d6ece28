<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KVĚTEN" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'květen'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M538x628S2d200498x576S11509483x550S11501505x601S20500504x535S11501500x548S1bb00487x487S21410523x566S2ff00482x483S21b00497x472">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="chest" palm="back" fingers="0.707106781187 0.0 0.707106781187" contact="palm"/>
    <place hand="L" location="neutral" offset="-0.0295 0.0 -0.0811" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <handshape hand="L" name="5"/>
    <place hand="P" location="chest" offset="0.0379 -0.012 0.0379" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0295 0.0 -0.0811" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="chest" offset="0.0829 -0.012 -0.0071" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="chest" offset="0.0379 -0.012 -0.0521" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <handshape hand="P" name="5"/>
    <place hand="P" location="chest" offset="-0.0071 -0.012 -0.0071" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="chest" offset="-0.0071 -0.012 -0.0071" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
