<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="LIST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'list'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M546x536S10001505x469S10009479x470S23d04519x464S23d1c454x465S23d02509x498S23d1a460x499S2fb04495x530">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0281 0.0 0.0034" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0281 0.0 -0.0034" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="-0.0771 0.0 -0.0666" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0209 0.0 -0.0734" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="-0.0281 0.0 -0.1366" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0281 0.0 -0.1434" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="294">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1856" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0944" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="294" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.1366" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.1434" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
