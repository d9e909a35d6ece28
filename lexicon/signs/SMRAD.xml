<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="SMRAD" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'smrad'; not played: face symbols" hands="one" license="CC BY-SA 3.0" fsw="M522x565S33400482x483S18507503x508S29204497x534S2f700479x546">
  <keyframe time="245">
    <handshape hand="P" name="bent-B"/>
    <place hand="P" location="neutral" offset="-0.0281 0.102 0.2036" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="136">
    <place hand="P" location="neutral" offset="-0.0456 0.102 0.1786" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="136" hold="200">
    <place hand="P" location="neutral" offset="-0.0281 0.102 0.1536" palm="back" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
