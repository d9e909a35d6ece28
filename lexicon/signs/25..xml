<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="25." source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '25. (datumy)'; (datumy)" hands="one" license="CC BY-SA 3.0" fsw="M544x519S1dc01456x481S14c01484x484S2f900462x514S22b06514x492">
  <keyframe time="438">
    <handshape hand="P" name="L"/>
    <place hand="P" location="neutral" offset="0.1 0.0 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="378" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="0.01 0.0 0.0068" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
