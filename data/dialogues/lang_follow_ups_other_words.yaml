name: Follow-ups in everyday words (any other ideas, rather not, ta, tell me everything, I'm off)
knowledge:
  - {problem: It is freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
  - {problem: It is freezing, cause: get cold, solution: drink a hot tea, context: [temperature], taught_by: Ann}
sessions:
  - speaker: Tina
    turns:
      - say: I'm freezing.
        expect: {act: suggest, solution: wear a coat}
      - say: Any other ideas?
        expect: {act: suggest, solution: drink a hot tea}
      - say: I'd rather not.
        expect: {act: ask_solvable, not_act: ask_why, matches: "another way to avoid getting cold"}
      - say: Brilliant, ta.
        expect: {not_act: [learned, ask_why]}
  - speaker: Uli
    day: 2
    turns:
      - say: Tell me everything you know.
        expect: {act: tell, matches: "wear a coat"}
      - say: Right, I'm off now, see you.
        expect: {act: goodbye, not_act: [ask_why, suggest]}
  - speaker: Vi
    day: 2
    turns:
      - say: Any other ideas?
        expect: {act: chat, not_act: suggest}
expect_no_knowledge:
  - {problem: rather}
  - {solution: brilliant}
