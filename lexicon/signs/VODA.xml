<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VODA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'voda B'" hands="one" license="CC BY-SA 3.0" fsw="M518x541S30004482x483S18111493x519S20600469x516">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <place hand="P" location="neck" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="neck" offset="0.0212 -0.045 -0.0212" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="neck" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187" contact="thumb"/>
  </keyframe>
</keyframes>
