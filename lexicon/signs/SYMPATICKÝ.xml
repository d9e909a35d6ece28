<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SYMPATICKÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'sympatický B'; written with the left hand; signed with the dominant hand, mirrored" hands="one" license="CC BY-SA 3.0" fsw="M535x545S30004482x483S1ed0e490x519S2e200515x513">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" offset="0.0498 0.0 0.1324" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="0.0723 -0.0225 0.1324" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0273 -0.045 0.1324" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0723 -0.0675 0.1324" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="0.0498 -0.09 0.1324" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
