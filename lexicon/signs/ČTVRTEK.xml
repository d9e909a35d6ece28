<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČTVRTEK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'čtvrtek A'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M551x612S19a50503x566S19a58471x566S26706509x587S26712453x587S2a500507x530S2a518475x529S2fb04493x606S36100482x483">
  <keyframe time="350">
    <handshape hand="P" name="Y"/>
    <handshape hand="L" name="Y"/>
    <place hand="P" location="neutral" offset="-0.0484 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0484 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="392">
    <place hand="P" location="neutral" offset="-0.1884 0.0 0.0" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1884 0.0 0.0" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.1659 0.0 0.0225" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2109 0.0 0.0225" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.2109 0.0 0.045" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1659 0.0 0.045" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.1659 0.0 0.0675" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.2109 0.0 0.0675" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.1884 0.0 0.09" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1884 0.0 0.09" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
