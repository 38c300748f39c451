name: '"Actually forget it, doesn''t matter" when asked how is kept as nothing'
sessions:
  - speaker: Wyn
    turns:
      - say: My feet hurt.
        expect: {act: ask_why}
      - say: I can't walk round the shops
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: actually forget it, doesn't matter
        expect: {not_act: learned}
expect_no_knowledge:
  - {solution: forget it}
