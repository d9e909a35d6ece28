<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŽENA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'žena'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M540x528S33000476x483S20800512x518S1d540519x488">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="F"/>
    <place hand="P" location="ear" palm="left" fingers="forward" contact="palm"/>
  </keyframe>
</keyframes>
