name: Imperative advice to "why" is kept as the solution, and the cause is asked again
sessions:
  - speaker: Ann
    turns:
      - say: It's raining.
        expect: {act: ask_why}
      - say: Take an umbrella.
        expect: {act: ask_why, not_act: [learned, ask_solvable]}
      - say: I'll get soaked.
        expect: {act: learned}
expect_knowledge:
  - {problem: raining, cause: get soaked, solution: take an umbrella}
expect_no_knowledge:
  - {cause: take an umbrella}
