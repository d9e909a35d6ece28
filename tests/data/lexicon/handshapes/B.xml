<keyframes gloss="B" source="reference/czech-signing.md §1.1" confidence="M" note="flat hand, thumb across">
  <keyframe time="0">
    <angles boneName="PPalecA" flex="30"/>
    <angles boneName="PPalecB" flex="40"/>
    <angles boneName="PPalecC" flex="20"/>
  </keyframe>
</keyframes>
