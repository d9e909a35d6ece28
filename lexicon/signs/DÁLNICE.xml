<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="DÁLNICE" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'dálnice B'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M538x527S18008465x474S18020506x492S26f00498x474S26f14462x495S2fc00493x516">
  <keyframe time="350">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0789 0.0 -0.061" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 0.061" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0789 -0.09 -0.061" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.09 0.061" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0789 0.0 -0.061" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 0.061" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0789 -0.09 -0.061" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.09 0.061" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0789 0.0 -0.061" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.0 0.061" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="302" hold="200">
    <place hand="P" location="neutral" offset="-0.0789 -0.09 -0.061" palm="forward" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0789 0.09 0.061" palm="back" fingers="up"/>
  </keyframe>
</keyframes>
