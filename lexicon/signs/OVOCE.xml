<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OVOCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'ovoce'; not played: face symbols; rub: the hand turned to reach the cheek; rub at the cheek (the arm cannot reach the ear with the hand as written)" hands="one" license="CC BY-SA 3.0" fsw="M535x526S32b10482x483S20310520x493S21100519x512">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="cheek" palm="back" fingers="up" contact="fist"/>
  </keyframe>
</keyframes>
