<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="TEPLOMĚR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'teploměr'; not played: body symbols; grasp: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M521x527S36d00479x474S10b02478x483S3780a464x477S37804465x508S37a00479x479S20800468x497S26516461x513">
  <keyframe time="350">
    <handshape hand="P" name="1-hinge"/>
    <place hand="P" location="neutral" palm="back" fingers="left"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <place hand="P" location="neutral" offset="-0.05 0.0 0.0" palm="back" fingers="left"/>
  </keyframe>
</keyframes>
