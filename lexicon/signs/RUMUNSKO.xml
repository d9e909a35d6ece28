<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="RUMUNSKO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'Rumunsko A'; rub: the hand turned to reach the neck; edited by hand after the import: the palm 3 cm to the signing side of the neck (lexicon/NOTES.md)" hands="one" license="CC BY-SA 3.0" fsw="M521x546S30004482x483S21100480x516S11501496x519">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="U"/>
    <place hand="P" location="neck" offset="-0.03 0 0" palm="back" fingers="up" contact="palm"/>
  </keyframe>
</keyframes>
