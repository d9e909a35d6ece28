<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="RUMUNSKO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'Rumunsko A'; rub: the hand turned to reach the neck" hands="one" license="CC BY-SA 3.0" fsw="M521x546S30004482x483S21100480x516S11501496x519">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neck" palm="back" fingers="up" contact="palm"/>
  </keyframe>
</keyframes>
