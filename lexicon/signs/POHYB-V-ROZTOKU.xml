<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="POHYB-V-ROZTOKU" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="M" note="SignWriting 'pohyb v roztoku'; two hands, mirrored; edited by hand after the import: the left hand 2 cm forward (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M532x552S14c52500x452S14c5a470x488S22522486x448S22526500x484S27102517x476S27116468x512">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0417 0.0 0.122" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0417 -0.02 -0.122" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 0.122" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 -0.02 -0.122" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0417 0.0 0.122" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0417 -0.02 -0.122" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.025 0.0 0.122" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 -0.02 -0.122" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0417 0.0 0.122" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0417 -0.02 -0.122" palm="down" fingers="right"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.122" palm="down" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.025 -0.02 -0.122" palm="down" fingers="right"/>
  </keyframe>
</keyframes>
