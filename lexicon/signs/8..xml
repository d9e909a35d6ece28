<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="8." source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '8. (třída, ročník) B'; (třída, ročník); two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M531x533S14c09473x470S11e01506x468S2e200511x501S2e218470x501">
  <keyframe time="350">
    <handshape hand="P" name="3"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0518 0.0 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0518 0.0 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.0293 -0.0225 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0743 -0.0225 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0743 -0.045 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0293 -0.045 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0293 -0.0675 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0743 -0.0675 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.0518 -0.09 0.0017" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0518 -0.09 -0.0017" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
