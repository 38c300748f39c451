name: A mishap without a complaint word is a problem (the ice cream)
sessions:
  - speaker: Mia
    turns:
      - say: I dropped my ice cream.
        expect: {act: ask_why, matches: "why dropping your ice cream is a problem"}
      - say: My son will cry.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Buy him another one at the kiosk.
        expect: {act: learned}
  - speaker: Noah
    day: 2
    turns:
      - say: Oh no, I dropped my ice cream!
        expect: {act: suggest, solution: buy him another one at the kiosk}
expect_knowledge:
  - {problem: drop my ice cream, cause: my son will cry}
