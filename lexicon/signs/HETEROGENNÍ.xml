<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="HETEROGENNÍ" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="M" note="SignWriting 'heterogenní'; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M566x532S10019485x468S10011496x469S22b05518x506S22b13455x502S23703530x485S23715434x480S2fb04490x526">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.0227 0.0 -0.0034" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="-0.0227 0.0 0.0034" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="302">
    <place hand="P" location="neutral" offset="-0.0409 0.0 -0.067" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0409 0.0 -0.0602" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0409 0.0 -0.067" palm="0.707106781187 0.0 -0.707106781187" fingers="0.9938837346736189 0.0 0.11043152607484648"/>
    <place hand="L" location="neutral" offset="0.0409 0.0 -0.0602" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.9938837346736189 0.0 0.11043152607484648"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0409 0.0 -0.067" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0409 0.0 -0.0602" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0409 0.0 -0.067" palm="0.707106781187 0.0 -0.707106781187" fingers="0.9938837346736189 0.0 0.11043152607484648"/>
    <place hand="L" location="neutral" offset="0.0409 0.0 -0.0602" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.9938837346736189 0.0 0.11043152607484648"/>
  </keyframe>
  <keyframe time="140">
    <place hand="P" location="neutral" offset="-0.0409 0.0 -0.067" palm="0.707106781187 0.0 -0.707106781187" fingers="0.707106781187 0.0 0.707106781187"/>
    <place hand="L" location="neutral" offset="0.0409 0.0 -0.0602" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.707106781187 0.0 0.707106781187"/>
  </keyframe>
  <keyframe time="140" hold="200">
    <place hand="P" location="neutral" offset="-0.0409 0.0 -0.067" palm="0.707106781187 0.0 -0.707106781187" fingers="0.9938837346736189 0.0 0.11043152607484648"/>
    <place hand="L" location="neutral" offset="0.0409 0.0 -0.0602" palm="-0.707106781187 0.0 -0.707106781187" fingers="-0.9938837346736189 0.0 0.11043152607484648"/>
  </keyframe>
</keyframes>
