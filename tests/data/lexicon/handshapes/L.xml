<keyframes gloss="L" source="reference/czech-signing.md §1.1" confidence="M" note="thumb and index">
  <keyframe time="0">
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
