<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="MODŘINA" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'modřina A'; not played: body symbols; two hands, base; edited by hand after the import: the U hand's fingertips touch under the chin, not the thumb, and the written arc is half as high (lexicon/NOTES.md)" hands="both" license="CC BY-SA 3.0" fsw="M532x638S30003479x426S11510469x450S2b700451x453S20e00486x462S15302507x590S36d00479x579S2ff00482x540S20500496x590S20500469x607S20500508x627S22a04503x610S1530a457x593S2fd00475x625">
  <keyframe time="350">
    <handshape hand="P" name="U"/>
    <handshape hand="L" name="C"/>
    <place hand="P" location="neck" palm="left" fingers="up" contact="fingertip"/>
    <place hand="L" location="neutral" offset="0.0316 0.0 -0.1779" palm="back" fingers="right"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neck" offset="0.0175 0.0 0.0125" palm="left" fingers="up" contact="fingertip"/>
  </keyframe>
  <keyframe time="195">
    <place hand="P" location="neck" offset="0.0 0.0 0.025" palm="left" fingers="up" contact="fingertip"/>
  </keyframe>
  <keyframe time="230" hold="200">
    <handshape hand="P" name="C"/>
    <place hand="P" location="neck" palm="back" fingers="left" contact="thumb"/>
  </keyframe>
</keyframes>
