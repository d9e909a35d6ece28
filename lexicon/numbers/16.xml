<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="16" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '16 B'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M529x526S14c0a471x476S25524507x504S25524491x504S1f503507x474">
  <keyframe time="350">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0467 0.0 0.0085" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0467 0.0 -0.0085" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0467 -0.0354 -0.0269" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0467 -0.0354 -0.0439" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0467 -0.0708 -0.0623" palm="back" fingers="0.707106781187 0.0 -0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0467 -0.0708 -0.0793" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
