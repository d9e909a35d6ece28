<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SLON" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'slon B'" hands="one" license="CC BY-SA 3.0" fsw="M550x518S2ff00482x483S16d10492x492S2c300524x488S2d200520x459S20312526x439">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.0566 0.102 0.3357" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1016 0.102 0.3807" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1466 0.102 0.3357" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1016 0.102 0.2907" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0566 0.102 0.3357" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1016 0.102 0.3807" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1466 0.102 0.3357" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.1016 0.102 0.2907" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="0.0566 0.102 0.3357" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
