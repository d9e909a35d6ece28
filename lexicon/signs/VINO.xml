<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VINO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'vino'; not played: body symbols; rub: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M523x527S37b06507x501S37b06476x519S20300493x494S20300493x512S26920492x473S21100510x506">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0 0.0 0.061" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 0.061" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
