name: Priya teaches the alterations shop for a dress that is too long; Chloe gets it, Rosa (heels too high) does not
description: >
  Written blind (see README.md). Day 1 Priya teaches: my wedding dress is too long -> I'll
  trip going down the aisle -> get it taken up at the alterations shop upstairs. Day 2
  Chloe's bridesmaid dress drags along the floor. Day 3 Rosa wobbles in shoes that are too
  high: also tripping at a wedding, but a different problem.
sessions:
  - speaker: Priya
    turns:
      - say: "I'm so stressed."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My wedding dress is too long."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll trip going down the aisle."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting it taken up at the alterations shop upstairs."
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: "The bridesmaid dress I've just bought drags along the floor when I walk."
        expect: {act: suggest, matches: "alteration"}
  - speaker: Rosa
    day: 3
    turns:
      - say: "My wedding shoes are far too high, I'm wobbling all over the place."
        expect: {not_act: suggest}
