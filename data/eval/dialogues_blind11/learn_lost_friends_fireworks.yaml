name: "blind11: Jaco teaches about \"I've lost my friends in the crowd.\"; Chloe benefits, Ravi (near miss) does not"
description: "Written blind on 2026-12-24. Setting: New Year's Eve fireworks crowd. Teacher: Jaco (South African). Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Jaco"
    day: 1
    turns:
      - say: "Eish, not again."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I've lost my friends in the crowd."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "We'll miss the countdown together."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By meeting at the big clock by the main entrance."
        expect: {act: learned}
  - speaker: "Chloe"
    day: 2
    turns:
      - say: "I've got split up from my mates in all this crush."
        expect: {act: suggest, matches: "clock"}
  - speaker: "Ravi"
    day: 3
    turns:
      - say: "I've lost my gloves somewhere in the crowd."
        expect: {not_act: suggest}
