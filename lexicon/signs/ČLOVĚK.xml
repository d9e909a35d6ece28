<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ČLOVĚK" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'člověk B'; not played: body symbols; rub: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M540x525S36d00479x476S15402488x494S2e500517x498S21100494x511">
  <keyframe time="350">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.025 0.0 0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.05 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.025 0.0 0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.05 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="0.025 0.0 -0.025" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
