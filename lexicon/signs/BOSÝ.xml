<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="BOSÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'bosý B'; not played: body symbols; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M546x538S1f510511x523S1f518474x523S2f700493x525S2f203455x521S2f207529x522S37802458x496S3780a524x493S37809458x466S37801531x462">
  <keyframe time="245">
    <handshape hand="P" name="thumb"/>
    <handshape hand="L" name="thumb"/>
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0654 0.0 0.0" palm="right" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 -0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.129 0.0 -0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.129 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 -0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.129 0.0 -0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.129 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0018 0.0 0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0018 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0018 0.0 0.0636" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178">
    <place hand="P" location="neutral" offset="-0.0018 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
  <keyframe time="178" hold="200">
    <place hand="P" location="neutral" offset="-0.0654 0.0 0.0" palm="left" fingers="up"/>
  </keyframe>
</keyframes>
