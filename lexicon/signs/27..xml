<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="27." source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting '27. (datumy) B'; (datumy); two hands, base" hands="both" license="CC BY-SA 3.0" fsw="M543x569S14c09457x497S1dc20490x493S1dc01473x453S1dc50518x539S26900477x431S23c04520x508">
  <keyframe time="350">
    <handshape hand="P" name="L"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="0.0236 0.0 0.0152" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.1205 0.0 -0.0051" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="0.0236 0.0 0.0152" palm="forward" fingers="0.0 -0.6246950475544243 0.7808688094430303"/>
  </keyframe>
  <keyframe time="239">
    <place hand="P" location="neutral" offset="-0.0079 0.0 -0.0298" palm="forward" fingers="up"/>
  </keyframe>
  <keyframe time="239" hold="200">
    <place hand="P" location="neutral" offset="0.0236 0.0 -0.0748" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
