<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KALKULAČKA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'kalkulačka B'" hands="one" license="CC BY-SA 3.0" fsw="M529x563S14e50471x453S22620471x441S2ea32504x453S2fb07500x438S20350473x541S2ea00493x538">
  <keyframe time="350">
    <handshape hand="P" name="claw"/>
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0131 0.0 0.2444" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2194" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0369 0.0 0.2444" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0131 0.0 0.2444" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2194" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0369 0.0 0.2444" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0131 0.0 0.2944" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0381 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0131 0.0 0.2444" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0131 0.0 0.2944" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0381 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.0131 0.0 0.2444" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <handshape hand="P" name="S"/>
    <place hand="P" location="neutral" offset="-0.0119 0.0 0.2694" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
