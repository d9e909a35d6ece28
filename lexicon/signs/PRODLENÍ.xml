<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="PRODLENÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'prodlení'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M533x537S17102493x497S1710a467x497S2b700487x462S2b710468x463S2f720521x466S2fc00485x526">
  <keyframe time="245">
    <handshape hand="P" name="C"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neutral" offset="-0.0281 0.0 0.0" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0281 0.0 0.0" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="136">
    <place hand="P" location="neutral" offset="-0.0106 0.0 0.025" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0456 0.0 0.025" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="136" hold="200">
    <place hand="P" location="neutral" offset="-0.0281 0.0 0.05" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="0.0281 0.0 0.05" palm="back" fingers="right"/>
  </keyframe>
</keyframes>
