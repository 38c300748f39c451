name: "blind14 yoga studio: a mat sliding on the floor, a towel underneath"
description: >-
  Written blind on 2026-12-24. Sian, a Welsh speaker at the yoga studio, teaches that
  a mat sliding on the floor makes you fall over, and that a towel underneath stops
  it. On day 2 Josh says his mat skids every time he moves and must be offered the
  towel. On day 3 Leanne's mat smells of sweat, a different problem, and must not get
  the towel.
sessions:
  - speaker: Sian
    day: 1
    turns:
      - say: "Oh, it's so annoying, it is."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My yoga mat keeps sliding on the floor."
        expect: {act: ask_why}
      - say: "I will fall over."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting a towel underneath it."
        expect: {act: learned}
  - speaker: Josh
    day: 2
    turns:
      - say: "This mat won't stay put, it skids across the floor every time I move."
        expect: {act: suggest, matches: "towel"}
      - say: "Nice one, thanks."
        expect: {act: welcome}
  - speaker: Leanne
    day: 3
    turns:
      - say: "My yoga mat absolutely stinks of sweat."
        expect: {not_act: suggest, not_matches: "towel"}
expect_knowledge:
  - {solution: "put a towel underneath it"}
