name: Olivia can't get the pram up the escalator, Marcus can't take his buggy on it
sessions:
  - speaker: Olivia
    turns:
      - say: "I can't get the pram up the escalator."
        expect: {act: ask_why}
      - say: "I need to get to the top floor for the cinema."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Use the lift next to the fountain."
        expect: {act: learned}
  - speaker: Marcus
    day: 2
    turns:
      - say: "I can't take my buggy on the escalator."
        expect: {act: suggest, matches: "lift"}
      - say: "Nice one, thanks."
        expect: {act: welcome}
expect_knowledge:
  - {solution: "use the lift next to the fountain"}
