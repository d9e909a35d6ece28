<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SVÁŘEČ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'svářeč'; not played: face symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M554x594S1000a485x579S1dc40503x535S23004529x549S2f700539x536S32a00482x488S31600482x488S30104482x477">
  <keyframe time="245">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0443" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="-0.0566 0.0 -0.2031" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0443" palm="left" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
  <keyframe time="98">
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0443" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="98" hold="200">
    <place hand="P" location="neutral" offset="-0.0383 0.0 0.0443" palm="left" fingers="0.0 -0.7808688094430303 -0.6246950475544243"/>
  </keyframe>
</keyframes>
