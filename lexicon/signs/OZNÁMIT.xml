<?xml version="1.0" encoding="UTF-8"?>
<keyframes gloss="OZNÁMIT" source="SignPuddle Online, puddle 52 Slovník CZ (via J22Melody/signwriting-translation); entry source UPOL" confidence="L" note="SignWriting 'oznámit A (ohlásit něco)'; (ohlásit něco); two hands, independent" hands="both" license="CC BY-SA 3.0" fsw="M532x513S15d59468x490S18541505x487S20610474x501">
  <keyframe time="350" hold="200">
    <handshape hand="P" name="bent-B"/>
    <handshape hand="L" name="B-thumb"/>
    <place hand="P" location="neutral" offset="0.025 0.0 0.0" palm="0.707106781187 0.707106781187 0.0" fingers="0.707106781187 -0.707106781187 0.0"/>
    <place hand="L" location="neutral" offset="-0.025 0.0 0.0" palm="down" fingers="-0.707106781187 -0.707106781187 0.0"/>
  </keyframe>
</keyframes>
