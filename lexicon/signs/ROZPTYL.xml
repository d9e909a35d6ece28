<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="ROZPTYL" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'rozptyl'; two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M545x535S18540484x520S18548456x520S26901465x493S26900484x490S26907501x494S15241519x466S26606470x466">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="0.0769 0.0 -0.1073" palm="left" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1467 0.0 -0.1073" palm="right" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0769 0.0 -0.1073" palm="left" fingers="0.3398033584061293 -0.9404965059030871 0.0"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0769 0.0 -0.1073" palm="left" fingers="forward"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0769 0.0 -0.1073" palm="left" fingers="-0.3398033584061293 -0.9404965059030871 0.0"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.0131 0.0 -0.1073" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
