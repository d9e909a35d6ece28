<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="KVANTIFIKÁTOR" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source IMoTeSP" confidence="L" note="SignWriting 'kvantifikátor'; two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M523x547S10e08491x453S10002493x461S20700502x509S1ef10493x527S1001a476x532">
  <keyframe time="350">
    <handshape hand="P" name="1"/>
    <handshape hand="L" name="V"/>
    <place hand="P" location="neutral" offset="0.0114 0.0 0.233" palm="back" fingers="left"/>
    <place hand="L" location="neutral" offset="-0.0386 0.0 0.233" palm="back" fingers="up"/>
  </keyframe>
  <keyframe time="420" hold="200">
    <handshape hand="P" name="G"/>
    <handshape hand="L" name="1"/>
    <place hand="P" location="neutral" offset="0.0176 0.0 -0.216" palm="left" fingers="up"/>
    <place hand="L" location="neutral" offset="0.0094 0.0 -0.2499" palm="down" fingers="right"/>
  </keyframe>
</keyframes>
