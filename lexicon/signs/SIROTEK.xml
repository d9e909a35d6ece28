<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SIROTEK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'sirotek'; not played: face symbols; touch at the chin (the arm cannot reach the neck with the hand as written)" hands="one" license="CC BY-SA 3.0" fsw="M540x541S34500482x482S15a01517x509S20500494x511S2e601484x507">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <place hand="P" location="chin" palm="back" fingers="0.707106781187 0.0 0.707106781187" contact="palm"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="0.0565 -0.012 -0.0071" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="0.0565 -0.012 -0.0707" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="-0.0071 -0.012 -0.0707" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="-0.0071 -0.012 -0.0071" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="0.0565 -0.012 -0.0071" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="0.0565 -0.012 -0.0707" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="chin" offset="-0.0071 -0.012 -0.0707" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="254" hold="200">
    <place hand="P" location="chin" offset="-0.0071 -0.012 -0.0071" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
