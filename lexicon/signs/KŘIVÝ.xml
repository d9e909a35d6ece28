<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KŘIVÝ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'křivý C'" hands="one" license="CC BY-SA 3.0" fsw="M524x536S15a50477x464S28a0b494x475S15a40510x509">
  <keyframe time="350">
    <handshape hand="P" name="B"/>
    <place hand="P" location="neutral" offset="0.1118 0.0 0.1525" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="276">
    <place hand="P" location="neutral" offset="0.0425 0.0 0.1228" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="276" hold="200">
    <place hand="P" location="neutral" offset="0.0128 0.0 0.0535" palm="left" fingers="forward"/>
  </keyframe>
</keyframes>
