name: "blind12: trousers far too long, the tailor takes them up"
description: "Written blind on 2026-12-24. Nkechi teaches that trousers that are too long make her trip and that the tailor on the first floor takes them up; Barry's jeans drag along the floor; Siobhan's trouser bottoms are soaked from puddles, a different problem."
sessions:
  - speaker: "Nkechi"
    day: 1
    turns:
      - say: "This is a right pain."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My new trousers are far too long."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I keep tripping over them."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting the tailor on the first floor to take them up."
        expect: {act: learned}
  - speaker: "Barry"
    day: 2
    turns:
      - say: "These jeans drag along the floor, they go right past my heels."
        expect: {act: suggest, matches: "tailor"}
  - speaker: "Siobhan"
    day: 3
    turns:
      - say: "The bottoms of my trousers are soaked from the puddles."
        expect: {not_act: suggest}
