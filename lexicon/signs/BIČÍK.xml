<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BIČÍK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source biol" confidence="M" note="SignWriting 'bičík'; not played: body symbols, face symbols" hands="one" license="CC BY-SA 3.0" fsw="M550x599S10020534x533S2a500529x566S34800483x483S36d10479x524">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <place hand="P" location="neutral" offset="-0.2145 0.0 0.0206" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.192 0.0 0.0431" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.237 0.0 0.0656" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.192 0.0 0.0881" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.2145 0.0 0.1106" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
