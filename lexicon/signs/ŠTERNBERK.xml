<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ŠTERNBERK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'Šternberk B'; not played: face symbols; surface: the hand turned to reach the ear" hands="one" license="CC BY-SA 3.0" fsw="M573x519S34500482x483S1ea01520x490S21404529x514S2e500550x485">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="ear" offset="-0.055 -0.01 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.03 -0.01 0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.005 -0.01 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.03 -0.01 -0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.055 -0.01 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.03 -0.01 0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.005 -0.01 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="ear" offset="-0.03 -0.01 -0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="ear" offset="-0.055 -0.01 0.0" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
