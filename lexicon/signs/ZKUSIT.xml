<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZKUSIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'zkusit'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M542x545S33b00482x482S10001509x508S10009470x508S2d606520x492S2d61e458x493S2fb04494x539">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0722 0.102 0.1832" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0722 0.102 0.1832" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.1172 0.0705 0.1832" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.1172 0.1335 0.1832" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="-0.1622 0.102 0.1832" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.1622 0.102 0.1832" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
