<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČÍNA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'Čína'; not played: body symbols; rub: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M523x521S36d00479x480S10002479x487S21100479x506S22a06494x506S22a04510x506">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.05 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.05 0.0 -0.05" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
