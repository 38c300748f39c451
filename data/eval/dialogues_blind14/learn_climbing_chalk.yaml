name: "blind14 kids' climbing wall: sweaty hands slipping off the holds, use chalk"
description: >-
  Written blind on 2026-12-24. Nicola, a mum of twins with the dog tied up outside,
  teaches at the kids' climbing wall that her son's hands are too sweaty to grip, so
  he slips off, and that chalk on his hands helps. On day 2 Marek says his daughter
  keeps losing her grip because her palms are damp and must be offered the chalk.
  On day 3 Amy's daughter is scared to go higher, a different problem, and must not
  get the chalk.
sessions:
  - speaker: Nicola
    day: 1
    turns:
      - say: "What a nightmare."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My son's hands are too sweaty to grip the holds."
        expect: {act: ask_why}
      - say: "He keeps slipping off the wall."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting chalk on his hands."
        expect: {act: learned}
  - speaker: Marek
    day: 2
    turns:
      - say: "My daughter keeps losing her grip on the wall, her palms are all damp."
        expect: {act: suggest, matches: "chalk"}
      - say: "Thank you."
        expect: {act: welcome}
  - speaker: Amy
    day: 3
    turns:
      - say: "My daughter's too scared to climb past the first hold."
        expect: {not_act: suggest, not_matches: "chalk"}
expect_knowledge:
  - {solution: "put chalk on his hands"}
