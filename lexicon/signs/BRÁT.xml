<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BRÁT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'brát'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M564x593S32405482x483S14c57538x526S20357499x572S26603517x553">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.2857 0.0 0.0816" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.2221 0.0636 0.0816" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
