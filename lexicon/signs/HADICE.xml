<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HADICE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'hadice'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M562x508S20350501x493S20358484x493S22c02520x492S22c16438x492" variants="D=M551x508S20350501x492S20358484x492S29212449x493S2920a520x494 E=M562x508S20350501x493S20358484x493S22c02520x492S22c16438x492">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="neutral" offset="0.0024 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0024 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="392" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
