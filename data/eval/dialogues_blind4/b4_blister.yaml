name: Gemma's new shoes give her a blister, Luis's boots do the same
sessions:
  - speaker: Gemma
    turns:
      - say: "Honestly. These shoes."
        expect: {act: [ask_bothered, ask_problem]}
      - say: "Yeah. I've got a blister on my heel."
        expect: {act: ask_why}
      - say: "It hurts every time I take a step."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting a plaster on it."
        expect: {act: learned}
  - speaker: Luis
    day: 2
    turns:
      - say: "Man, these boots gave me a blister."
        expect: {act: suggest, matches: "plaster"}
expect_knowledge:
  - {solution: "put a plaster on it"}
