<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="REPUBLIKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'republika B'" hands="one" license="CC BY-SA 3.0" fsw="M577x525S1ee20455x476S1f020484x483S1ef20516x484S1f120548x485S1f120424x481S26806473x509">
  <keyframe time="350">
    <handshape hand="P" name="G"/>
    <place hand="P" location="neutral" offset="0.2142 0.0 0.0203" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <place hand="P" location="neutral" offset="0.0142 0.0 0.0203" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
