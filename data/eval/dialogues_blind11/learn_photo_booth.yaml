name: "blind11: Lerato teaches about \"The photo booth took my money and gave me no photos.\"; Dougie benefits, Hannah (near miss) does not"
description: "Written blind on 2026-12-24. Setting: photo booth. Teacher: Lerato. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Lerato"
    day: 1
    turns:
      - say: "I can't believe this."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The photo booth took my money and gave me no photos."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I've wasted five pounds."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By ringing the number on the side of the booth for a refund."
        expect: {act: learned}
  - speaker: "Dougie"
    day: 2
    turns:
      - say: "Howay, that picture machine's swallowed me coins and nowt came out."
        expect: {act: suggest, matches: "refund"}
  - speaker: "Hannah"
    day: 3
    turns:
      - say: "I haven't got any coins for the photo booth."
        expect: {not_act: suggest}
