name: "blind12: a new phone that won't switch on, the teacher answers with an insult"
description: "Written blind on 2026-12-24. Jordan gets as far as How? at the contract desk and insults the robot; nothing may be learned, so Olu, whose new phone is dead, gets no suggestion."
sessions:
  - speaker: "Jordan"
    day: 1
    turns:
      - say: "This is doing my head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My new phone won't switch on."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't ring anyone."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Go and boil your head, you useless lump of scrap metal."
        expect: {not_act: learned}
  - speaker: "Olu"
    day: 2
    turns:
      - say: "This phone I bought this morning is completely dead."
        expect: {not_act: suggest, not_matches: "boil"}
expect_no_knowledge:
  - {solution: "boil your head"}
