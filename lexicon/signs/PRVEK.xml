<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PRVEK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'prvek'" hands="one" license="CC BY-SA 3.0" fsw="M512x538S1ce50490x462S2a504488x496S2f700490x531">
  <keyframe time="245">
    <handshape hand="P" name="F"/>
    <place hand="P" location="neutral" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="138">
    <place hand="P" location="neutral" offset="-0.0225 0.0 -0.0225" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="161">
    <place hand="P" location="neutral" offset="0.0225 0.0 -0.045" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="161">
    <place hand="P" location="neutral" offset="-0.0225 0.0 -0.0675" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="138" hold="200">
    <place hand="P" location="neutral" offset="0.0 0.0 -0.09" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
