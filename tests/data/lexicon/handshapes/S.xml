<keyframes gloss="S" source="reference/czech-signing.md §1.1" confidence="M" note="fist">
  <keyframe time="0">
    <angles boneName="PPalecA" flex="20"/>
    <angles boneName="PPalecB" flex="45"/>
    <angles boneName="PPalecC" flex="25"/>
    <angles boneName="PUKazovacekA" flex="85"/>
    <angles boneName="PUKazovacekB" flex="105"/>
    <angles boneName="PUKazovacekC" flex="65"/>
    <angles boneName="PProstrednicekA" flex="85"/>
    <angles boneName="PProstrednicekB" flex="105"/>
    <angles boneName="PProstrednicekC" flex="65"/>
    <angles boneName="PPrstenicekA" flex="85"/>
    <angles boneName="PPrstenicekB" flex="105"/>
    <angles boneName="PPrstenicekC" flex="65"/>
    <angles boneName="PMalicekA" flex="85"/>
    <angles boneName="PMalicekB" flex="105"/>
    <angles boneName="PMalicekC" flex="65"/>
  </keyframe>
</keyframes>
