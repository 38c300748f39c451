name: A non-answer to "Is it possible to solve this?" is not a solution
sessions:
  - speaker: Lena
    turns:
      - say: I'm starving.
        expect: {act: ask_why}
      - say: I will faint.
        expect: {act: ask_solvable}
      - say: My husband is a chef.
        expect: {act: clarify, not_act: learned}
      - say: I'm starving.
        expect: {act: clarify, not_act: learned}
      - say: Eat a sandwich.
        expect: {act: learned}
expect_knowledge:
  - {problem: starving, cause: faint, solution: eat a sandwich}
expect_no_knowledge:
  - {solution: my husband is a chef}
  - {solution: starving}
