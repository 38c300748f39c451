name: Follow-ups in other words ("How do you know that?", "Says who?")
knowledge:
  - {problem: It is freezing, cause: get cold, solution: wear a coat, taught_by: Max}
sessions:
  - speaker: Xia
    turns:
      - say: Brr, I'm freezing.
        expect: {act: suggest}
      - say: How do you know that?
        expect: {act: explain, matches: "Max told me"}
  - speaker: Yan
    turns:
      - say: It's freezing.
        expect: {act: suggest}
      - say: Says who?
        expect: {act: explain, matches: "Max told me"}
