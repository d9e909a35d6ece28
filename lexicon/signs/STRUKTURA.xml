<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="STRUKTURA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="L" note="SignWriting 'struktura'; touch: no head symbol to tell where; held in neutral space" hands="one" license="CC BY-SA 3.0" fsw="M522x541S14c41496x514S14c47478x513S25120492x459S20700493x496">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <place hand="P" location="neutral" offset="-0.0593 0.0 -0.0068" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="197">
    <place hand="P" location="neutral" offset="-0.0368 0.0 0.0157" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0818 0.0 0.0382" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="231">
    <place hand="P" location="neutral" offset="-0.0368 0.0 0.0607" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
  <keyframe time="197" hold="200">
    <place hand="P" location="neutral" offset="-0.0593 0.0 0.0832" palm="0.707106781187 -0.707106781187 0.0" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
