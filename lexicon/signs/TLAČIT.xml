<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TLAČIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'tlačit B (např. auto)'; (např. auto); not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M547x561S32a00482x487S30c30489x492S30920490x479S20320510x546S26510459x527S26500533x545S26500533x527S26500533x510S26510460x544S26510459x510S20320488x546">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0552 0.0 0.0138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0552 -0.05 0.0138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0552 -0.1 0.0138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0552 -0.15 0.0138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0552 -0.2 0.0138" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230">
    <place hand="P" location="neutral" offset="-0.0414 -0.1875 0.0103" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.0414 -0.225 0.0103" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
