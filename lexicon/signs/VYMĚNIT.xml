<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="VYMĚNIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'vyměnit B (něco)'; (něco); two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M545x519S18550520x503S18558456x504S28b02487x481S28b1a472x482">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.1569 0.0 0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1569 0.0 -0.0034" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="334">
    <place hand="P" location="neutral" offset="-0.0569 0.0 -0.0366" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0569 0.0 0.0366" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="334" hold="200">
    <place hand="P" location="neutral" offset="0.025 0.0 0.0034" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 -0.0034" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
