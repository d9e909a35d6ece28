<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="STĚHOVAT-SE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'stěhovat se A'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M536x527S18550511x511S18558464x512S28a02471x489S28a1a493x489S2fc00493x474">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0993 0.0 0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0993 0.0 -0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="276">
    <place hand="P" location="neutral" offset="-0.0293 0.0 -0.0246" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0293 0.0 0.0246" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="276" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0034" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
