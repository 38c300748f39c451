name: "blind11: Sarah teaches about \"I've forgotten my son's ear defenders.\"; Gareth benefits, Fiona (near miss) does not"
description: "Written blind on 2026-12-24. Setting: sensory-friendly quiet hour. Teacher: Sarah, parent of a child with autism. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Sarah"
    day: 1
    turns:
      - say: "Why does this always happen to me?"
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I've forgotten my son's ear defenders."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "He'll get overwhelmed by the noise."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By borrowing a pair from the customer services desk."
        expect: {act: learned}
  - speaker: "Gareth"
    day: 2
    turns:
      - say: "Oh no, I've come out without my daughter's noise-blocking ear muffs."
        expect: {act: suggest, matches: "customer service"}
  - speaker: "Fiona"
    day: 3
    turns:
      - say: "I've forgotten my son's packed lunch."
        expect: {not_act: suggest}
