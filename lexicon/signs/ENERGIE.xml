<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand (lexicon/tools/signs.txt movement "file"): the keyframes of ENERGETICKÝ.xml, see lexicon/NOTES.md (issue 15) -->
<keyframes gloss="ENERGIE" hands="both" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL: the form of 'energetický A', taken for the noun" confidence="L" note="the adjective's SignWriting form (ENERGETICKÝ) for the noun; the provisional fists on both own shoulders could not reach them" license="CC BY-SA 3.0" fsw="M519x575S37909465x526S37906465x566S20304502x560S20352468x523S2033e458x551S2aa02480x535S32a00483x488S30114482x477S20500453x527S20500443x554">
  <keyframe time="350">
    <handshape hand="P" name="S"/>
    <handshape hand="L" name="S"/>
    <place hand="P" location="shoulder-other" palm="back" fingers="down" contact="fist"/>
    <place hand="L" location="neutral" offset="0.184 0.0 -0.0133" palm="up" fingers="left"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="shoulder-other" offset="0.045 -0.035 -0.01" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="shoulder-other" offset="0.0 -0.035 -0.055" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="255">
    <place hand="P" location="shoulder-other" offset="-0.045 -0.035 -0.01" palm="back" fingers="down"/>
  </keyframe>
  <keyframe time="255" hold="200">
    <place hand="P" location="shoulder-other" offset="0.0 -0.035 0.035" palm="down" fingers="left"/>
  </keyframe>
</keyframes>
