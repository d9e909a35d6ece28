<keyframes gloss="JET" hands="both">
  <keyframe time="0">
    <handshape hand="P" name="B"/>
    <handshape hand="L" name="B"/>
    <angles boneName="PPaze" flex="40" spread="10"/>
    <angles boneName="LPaze" flex="40" spread="10"/>
    <angles boneName="PPredlokti" flex="70"/>
    <angles boneName="LPredlokti" flex="70"/>
  </keyframe>
  <keyframe time="400" ease="smooth">
    <angles boneName="PPaze" flex="55" spread="10"/>
    <angles boneName="LPaze" flex="55" spread="10"/>
  </keyframe>
</keyframes>
