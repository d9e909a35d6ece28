<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KULTURA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation)" confidence="M" note="SignWriting 'kultura'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M533x537S2ff00482x482S10011506x488S10019468x507S29506502x522S29512463x491">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="-0.0518 0.102 0.3222" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0857 0.102 0.1934" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0768 0.102 0.3472" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.1107 0.102 0.1684" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0518 0.102 0.3722" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0857 0.102 0.1434" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0268 0.102 0.3472" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0607 0.102 0.1684" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.0518 0.102 0.3222" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0857 0.102 0.1934" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
</keyframes>
