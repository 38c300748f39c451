name: Bob's grandson and the wasp, Jade's lemonade and the wasp
sessions:
  - speaker: Bob
    turns:
      - say: "There's a blasted wasp round our table."
        expect: {act: ask_why}
      - say: "My grandson might get stung. He's allergic, you see."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Move to a table inside."
        expect: {act: learned}
      - say: "Thank you, goodbye."
        expect: {act: [welcome, goodbye]}
  - speaker: Jade
    day: 2
    turns:
      - say: "Ugh a wasp keeps landing on my lemonade 🐝"
        expect: {act: suggest, matches: "inside"}
      - say: "Thanks, bye!"
        expect: {act: [welcome, goodbye], not_act: suggest}
expect_knowledge:
  - {solution: "move to a table inside"}
