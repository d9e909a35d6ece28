<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TETA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'teta'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="L538x549S11520520x451S11528464x451S29930520x492S29904524x517S29938467x491S2991c462x516">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="U"/>
    <place hand="P" location="neutral" offset="-0.1298 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.0" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.1173 0.0 0.0125" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1423 0.0 0.0125" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1423 0.0 0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1173 0.0 0.025" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1173 0.0 0.0375" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1423 0.0 0.0375" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.1298 0.0 0.05" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.05" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.1423 0.0 0.0375" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1423 0.0 0.0625" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1173 0.0 0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1173 0.0 0.075" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1423 0.0 0.0125" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1423 0.0 0.0875" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.1298 0.0 0.0" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.1" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172">
    <place hand="P" location="neutral" offset="-0.1173 0.0 0.0125" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1173 0.0 0.0875" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1423 0.0 0.025" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1423 0.0 0.075" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="190">
    <place hand="P" location="neutral" offset="-0.1173 0.0 0.0375" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1173 0.0 0.0625" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="172" hold="200">
    <place hand="P" location="neutral" offset="-0.1298 0.0 0.05" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1298 0.0 0.05" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
