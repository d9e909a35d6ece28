<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VZDY" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'vzdy'" hands="one" license="CC BY-SA 3.0" fsw="M525x519S19a40497x482S29008475x492">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <place hand="P" location="neutral" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neutral" offset="0.0175 0.0 0.025" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="195" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 0.05" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
