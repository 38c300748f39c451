name: Goodbyes and thanks in other words are no problem
knowledge:
  - {problem: It is freezing, cause: get cold, solution: wear a coat, taught_by: Max}
sessions:
  - speaker: Vic
    turns:
      - say: I'm freezing.
        expect: {act: suggest}
      - say: Cheers!
        expect: {act: welcome}
  - speaker: Wes
    turns:
      - say: Right, I'm off now, see you.
        expect: {not_act: [ask_why, suggest, ask_bothered]}
expect_no_knowledge:
  - {problem: "off"}
