<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ODPOČÍVAT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'odpočívat C'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M527x591S33600476x487S34610493x504S31630490x496S30928491x479S14c02496x565S14c0a481x568S20700495x551S2f402515x543S2f411481x545S2fc00494x533">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0021 0.0 -0.1557" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0521 0.0 -0.1557" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0271 0.0 -0.1905" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0273 0.0 -0.1658" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.2355" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0273 0.0 -0.2294" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0629 0.0 -0.1905" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0363 0.0 -0.2294" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.1455" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0363 0.0 -0.1658" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0271 0.0 -0.1905" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0273 0.0 -0.1658" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.2355" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0273 0.0 -0.2294" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0629 0.0 -0.1905" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0363 0.0 -0.2294" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="neutral" offset="-0.0179 0.0 -0.1455" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0363 0.0 -0.1658" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
