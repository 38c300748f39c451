name: A heap of nouns is asked again; a thing that got wet is where the trouble came from
sessions:
  - speaker: Ros
    turns:
      - say: My phone has no signal.
        expect: {act: ask_why}
      - say: banana trampoline purple
        expect: {not_act: learned}
      - say: I can't call my daughter to pick me up.
        expect: {act: ask_solvable}
  - speaker: Ned
    turns:
      - say: The barrier won't lift.
        expect: {act: ask_why}
      - say: I think my ticket got wet and the machine can't read it
        expect: {act: ask_solvable}
expect_knowledge:
  - {problem: my phone has no signal, cause: not be able to call my daughter to pick me up}
  - {problem: the barrier won't lift, cause: ticket got wet, relation: origin}
expect_no_knowledge:
  - {cause: banana trampoline purple}
