<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VÁZA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'váza B'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x533S15e11502x508S15e19478x508S29f31508x481S29f39473x481S22a34508x477S22a34485x477S22a36488x497S22a36504x497S22a11478x468S22a07509x468">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.0213 0.0 0.0" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0213 0.0 0.0" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="0.0328 0.0 0.0095" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0754 0.0 0.0095" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="0.0423 0.0 0.0636" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0849 0.0 0.0636" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="0.0328 0.0 0.1177" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0754 0.0 0.1177" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.0213 0.0 0.1272" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0213 0.0 0.1272" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0213 0.0 0.0772" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0213 0.0 0.0772" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0213 0.0 0.0272" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0213 0.0 0.0272" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0713 0.0 0.0272" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0287 0.0 0.0272" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.1213 0.0 0.0272" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0787 0.0 0.0272" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.1567 0.0 0.0626" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0433 0.0 0.0626" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
