name: "blind12: low blood sugar for a pump user, a full-sugar drink"
description: "Written blind on 2026-12-24. Declan teaches that dropping blood sugar may make him pass out and that a full-sugar fizzy drink solves it; Shona is having a hypo; Viktor's blood sugar is too high, where sugar is the wrong answer."
sessions:
  - speaker: "Declan"
    day: 1
    turns:
      - say: "Oh, for goodness' sake, not now."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My blood sugar is dropping."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I might pass out."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By drinking a full-sugar fizzy drink straight away."
        expect: {act: learned}
  - speaker: "Shona"
    day: 2
    turns:
      - say: "I think I'm having a hypo, I've gone all shaky."
        expect: {act: suggest, matches: "drink"}
  - speaker: "Viktor"
    day: 3
    turns:
      - say: "My blood sugar's way too high."
        expect: {not_act: suggest}
