name: Wearing gloves would help, said to why, is a way to solve it, not a cause
sessions:
  - speaker: Omar
    turns:
      - say: My hands are frozen.
        expect: {act: ask_why}
      - say: Wearing gloves would help.
        expect: {act: ask_why, not_act: ask_solvable}
      - say: I won't be able to hold my bags.
        expect: {act: learned}
expect_no_knowledge:
  - {cause: wear gloves}
expect_knowledge:
  - {solution: wear gloves}
