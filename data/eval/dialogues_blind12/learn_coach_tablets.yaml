name: "blind12: tablets locked on the tour coach, ring the tour company"
description: "Written blind on 2026-12-24. Edna teaches that her tablets locked on the coach must be taken with lunch and that ringing the tour company reaches the driver; Walter's pills are shut in the bus with the driver gone; Phyllis left her tablets at home, a different problem."
sessions:
  - speaker: "Edna"
    day: 1
    turns:
      - say: "Why does this always happen to me? It's so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, love."
        expect: {act: ask_problem}
      - say: "My tablets are locked on the coach."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I have to take them with my lunch."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By ringing the tour company, they can get hold of the driver."
        expect: {act: learned}
  - speaker: "Walter"
    day: 2
    turns:
      - say: "The driver's gone off somewhere and my pills are shut in the bus."
        expect: {act: suggest, matches: "tour company"}
  - speaker: "Phyllis"
    day: 3
    turns:
      - say: "I've left my tablets at home in Stoke."
        expect: {not_act: suggest}
