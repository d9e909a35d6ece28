<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ZPÁTKY-TAJNĚ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'zpátky-tajně'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M528x604S35b04482x482S18104473x550S1810c516x550S26624495x574">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="0.0216 0.0 -0.0947" palm="back" fingers="down"/>
    <place hand="L" location="neutral" offset="-0.0284 0.0 -0.0947" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="0.0216 0.09 -0.0947" palm="back" fingers="down"/>
    <place hand="L" location="neutral" offset="-0.0284 0.09 -0.0947" palm="back" fingers="down"/>
  </keyframe>
</keyframes>
