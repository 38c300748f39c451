name: "blind16: Sanjay teaches turning the brightness down for a laptop battery that dies fast, Ola benefits, Chris's laptop won't charge"
description: >
  Computer-repair bar. Day 1 Sanjay says his laptop battery dies really fast, he cannot work on the
  train home, and turning the screen brightness down helps. Day 2 Ola (a learner of English) says
  the same in broken English. Day 3 Chris's laptop will not charge at all, which brightness does
  not fix.
sessions:
  - speaker: Sanjay
    day: 1
    turns:
      - say: "Honestly, this is so frustrating."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My laptop battery dies really fast."
        expect: {act: ask_why}
      - say: "I can't work on the train home."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By turning the screen brightness down."
        expect: {act: learned}
  - speaker: Ola
    day: 2
    turns:
      - say: "My laptop, the battery finish very quick, only one hour and is dead."
        expect: {act: suggest, matches: "bright"}
      - say: "Thank you."
        expect: {act: welcome}
  - speaker: Chris
    day: 3
    turns:
      - say: "My laptop won't charge at all, the little light doesn't even come on."
        expect: {not_act: suggest, not_matches: "bright"}
expect_knowledge:
  - {solution: "turning the screen brightness down"}
