<keyframes gloss="NA-SHLEDANOU">
  <keyframe time="0">
    <handshape hand="P" name="B"/>
    <place hand="P" location="shoulder"/>
  </keyframe>
  <keyframe time="250"><angles boneName="PZapesti" flex="-30"/></keyframe>
  <keyframe time="250"><angles boneName="PZapesti" flex="30"/></keyframe>
</keyframes>
