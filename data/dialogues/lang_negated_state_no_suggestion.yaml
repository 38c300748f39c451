name: A negated state is not the state (nothing suggested, nothing learned)
knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
  - {problem: I am hungry, cause: faint, solution: eat a sandwich, taught_by: Lena}
sessions:
  - speaker: Kim
    turns:
      - say: I'm not hungry at all.
        expect: {not_act: [suggest, ask_why]}
      - say: We aren't cold.
        expect: {not_act: [suggest, ask_why]}
      - say: I'm not freezing, thanks.
        expect: {not_act: [suggest, ask_why]}
expect_no_knowledge:
  - {problem: not hungry}
  - {problem: not freezing}
