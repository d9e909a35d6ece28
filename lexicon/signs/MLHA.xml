<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MLHA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="M" note="SignWriting 'mlha'; not played: face symbols; two hands, mirrored" hands="both" license="CC BY-SA 3.0" fsw="M532x567S14c50508x536S14c58466x536S2ea06507x519S2ea12466x519S31500482x483">
  <keyframe time="350">
    <handshape hand="P" name="5"/>
    <handshape hand="L" name="5"/>
    <place hand="P" location="neutral" offset="-0.0756 0.0 0.0002" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 0.0002" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1006 0.0 0.0252" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1141 0.0 -0.0248" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0756 0.0 0.0502" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.0498" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0506 0.0 0.0252" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0641 0.0 -0.0248" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0756 0.0 0.0002" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 0.0002" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.1006 0.0 0.0252" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.1141 0.0 -0.0248" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0756 0.0 0.0502" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 -0.0498" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204">
    <place hand="P" location="neutral" offset="-0.0506 0.0 0.0252" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0641 0.0 -0.0248" palm="down" fingers="forward"/>
  </keyframe>
  <keyframe time="204" hold="200">
    <place hand="P" location="neutral" offset="-0.0756 0.0 0.0002" palm="down" fingers="forward"/>
    <place hand="L" location="neutral" offset="0.0891 0.0 0.0002" palm="down" fingers="forward"/>
  </keyframe>
</keyframes>
