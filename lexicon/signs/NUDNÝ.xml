<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NUDNÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'nudný'; not played: face symbols; edited by hand after the import: the palm 3 cm to the signing side of the neck (lexicon/NOTES.md)" hands="one" license="CC BY-SA 3.0" fsw="M540x533S30004482x483S15d00494x506S20600518x513S31600482x483">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <place hand="P" location="neck" offset="-0.03 0 0" palm="back" fingers="up" contact="palm"/>
  </keyframe>
  <keyframe time="194">
    <place hand="P" location="neck" offset="-0.03 0.018 -0.01" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="194" hold="200">
    <place hand="P" location="neck" offset="-0.03 0 0" palm="back" fingers="up" contact="palm"/>
  </keyframe>
</keyframes>
