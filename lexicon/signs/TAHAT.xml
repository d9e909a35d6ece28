<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TAHAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'tahat'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M537x535S1ea41487x485S1ea3f464x466S26a05516x498S26a15488x510S2fb05520x523">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.0349 0.0 -0.0491" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0349 0.0 0.0491" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0985 0.0636 -0.0491" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0287 0.0636 0.0491" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0349 0.0 -0.0491" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="0.0349 0.0 0.0491" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0985 0.0636 -0.0491" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.0287 0.0636 0.0491" palm="up" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
