name: "blind14 park-and-ride shuttle: a full minibus, book a seat on the app"
description: >-
  Written blind on 2026-12-24. Morwenna, a Cornish speaker at the shuttle stop,
  teaches that the shuttle bus being full makes her late for work, and that booking a
  seat on the app is the answer. On day 2 Stan, a man with a walking frame, says
  there's never any room on the park-and-ride minibus and must be offered the app.
  On day 3 Tegan's bus pass has run out, a different problem, and must not get it.
sessions:
  - speaker: Morwenna
    day: 1
    turns:
      - say: "Proper annoying, this is, my 'andsome."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The shuttle bus is always full."
        expect: {act: ask_why}
      - say: "I will be late for work."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By booking a seat on the app."
        expect: {act: learned}
  - speaker: Stan
    day: 2
    turns:
      - say: "There's never any room on that park and ride minibus, I've let two go past already."
        expect: {act: suggest, matches: "app|book"}
      - say: "Thank you kindly."
        expect: {act: welcome}
  - speaker: Tegan
    day: 3
    turns:
      - say: "my bus pass has run out"
        expect: {not_act: suggest, not_matches: "app"}
expect_knowledge:
  - {solution: "book a seat on the app"}
