<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SVOBODA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'svoboda'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M547x522S1ce01501x498S1ce09472x499S36d00479x497S2df08526x481S2df10459x478">
  <keyframe time="350">
    <handshape hand="P" name="F"/>
    <handshape hand="L" name="F"/>
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0067 -0.045 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0833 -0.045 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0517 0.0 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.1283 0.0 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0067 0.045 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0833 0.045 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
