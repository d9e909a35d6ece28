<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KONEV" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'konev'" hands="one" license="CC BY-SA 3.0" fsw="M530x521S19a04470x485S26602497x480S26606500x492S26602498x505">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neutral" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.09 0.0 0.0" palm="back" fingers="down"/>
  </keyframe>
</keyframes>
