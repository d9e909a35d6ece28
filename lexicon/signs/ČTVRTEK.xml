<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČTVRTEK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'čtvrtek A'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M551x612S19a50503x566S19a58471x566S26706509x587S26712453x587S2a500507x530S2a518475x529S2fb04493x606S36100482x483">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <handshape hand="L" name="Y"/>
    <place hand="P" location="neutral" offset="-0.0586 0.0 -0.1692" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0383 0.0 -0.1692" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="392">
    <place hand="P" location="neutral" offset="-0.1986 0.0 -0.1692" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1783 0.0 -0.1692" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.1761 0.0 -0.1467" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2008 0.0 -0.1467" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.2211 0.0 -0.1242" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1558 0.0 -0.1242" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.1761 0.0 -0.1017" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2008 0.0 -0.1017" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.1986 0.0 -0.0792" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1783 0.0 -0.0792" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
