<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HESLO" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'heslo'" hands="one" license="CC BY-SA 3.0" fsw="M538x535S30004482x482S19a40485x515S26600522x485" variants="-=M530x563S2ff00481x438S14710492x432S2ff00482x526S22b06500x544S22b04491x456S14b10475x545">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neutral" offset="0.0634 0.0 0.1731" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0634 -0.09 0.1731" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
