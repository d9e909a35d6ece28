<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ÚZEMÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'území'" hands="one" license="CC BY-SA 3.0" fsw="M529x570S20312506x468S20350499x463S2a508496x429S14c50505x539S2eb32471x547">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0079 0.0 0.1672" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="0.0146 0.0 0.1897" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0304 0.0 0.2122" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="0.0146 0.0 0.2347" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.0079 0.0 0.2572" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0371 0.0 0.2122" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0079 0.0 0.1672" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0529 0.0 0.2122" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0079 0.0 0.2572" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="0.0371 0.0 0.2122" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0079 0.0 0.1672" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.0529 0.0 0.2122" palm="down" fingers="left"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.0079 0.0 0.2572" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
