<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ASIE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'Asie B'" hands="one" license="CC BY-SA 3.0" fsw="M525x518S2ff00482x483S21100495x482S1c501500x456">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="forehead" palm="back" fingers="0.707106781187 0.0 0.707106781187" contact="palm"/>
  </keyframe>
</keyframes>
