<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ABSTRAKCE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'abstrakce'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M552x577S14c20529x449S14c28448x449S2df00523x426S2df18465x423S14c00502x449S14c08477x449S2fb04494x486S14c20495x522S2e601515x543">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.203 0.0 0.099" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.226 0.0 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.158 -0.045 0.099" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.271 -0.045 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.113 0.0 0.099" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.316 0.0 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.158 0.045 0.099" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.271 0.045 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="neutral" offset="-0.203 0.0 0.099" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.226 0.0 0.099" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.1394 0.0 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.1394 0.0 0.0354" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.203 0.0 0.0354" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.203 0.0 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.1394 0.0 0.099" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.1394 0.0 0.0354" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254">
    <place hand="P" location="neutral" offset="-0.203 0.0 0.0354" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="254" hold="200">
    <place hand="P" location="neutral" offset="-0.203 0.0 0.099" palm="forward" fingers="up"/>
  </keyframe>
</keyframes>
