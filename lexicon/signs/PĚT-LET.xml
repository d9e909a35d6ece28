<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PĚT-LET" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'pět let'" hands="one" license="CC BY-SA 3.0" fsw="M523x516S14c01478x487S2e800508x484">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 0.045" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.045 0.0 -0.045" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
