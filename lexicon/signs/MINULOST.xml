<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MINULOST" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'minulost'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M565x596S2ff00482x482S15d09513x528S15d01542x505S2eb30540x528S2eb14527x551S26624525x493S2fb04535x590">
  <keyframe time="350">
    <handshape hand="P" name="B-thumb"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="-0.306 0.0 0.2307" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.2294 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.261 0.0 0.2757" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.1844 0.0 0.1198" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.216 0.0 0.2307" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.1394 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.261 0.0 0.1857" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.1844 0.0 0.0298" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.306 0.0 0.2307" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.2294 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.261 0.0 0.2757" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.1844 0.0 0.1198" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.216 0.0 0.2307" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.1394 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.261 0.0 0.1857" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.1844 0.0 0.0298" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.306 0.0 0.2307" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.2294 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.306 0.09 0.2307" palm="back" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.2744 0.0 0.0298" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.3194 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.2744 0.0 0.1198" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.2294 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.2744 0.0 0.0298" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.3194 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.2744 0.0 0.1198" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="255">
    <place hand="L" location="neutral" offset="-0.2294 0.0 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="L" location="neutral" offset="-0.2294 0.09 0.0748" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
