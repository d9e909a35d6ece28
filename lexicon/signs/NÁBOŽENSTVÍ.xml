<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="NÁBOŽENSTVÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'náboženství A'; not played: body symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M542x541S36d00479x460S14c12501x490S14c1a467x490S27100502x517S27114458x516S20500511x476S2fb04493x535S20500479x476">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0552 -0.09 0.0" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0552 0.09 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0552 0.0 0.0" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0552 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0552 -0.09 0.0" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0552 0.09 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0552 0.0 0.0" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0552 0.0 0.0" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0552 -0.09 0.0" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0552 0.09 0.0" palm="down" fingers="right"/>
  </keyframe>
</keyframes>
