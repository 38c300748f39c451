name: "blind12: a streaming nose in flu season, tissues from the stall"
description: "Written blind on 2026-12-24. Gareth teaches that a nose that won't stop running has him dripping everywhere and that the tissue stall by the entrance solves it; Funmilayo's nose is pouring; Rhona's cold has cleared up, the same trouble already over."
sessions:
  - speaker: "Gareth"
    day: 1
    turns:
      - say: "I'm so fed up with this."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My nose won't stop running."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'm dripping all over everything."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By buying a pack of tissues from the stall by the entrance."
        expect: {act: learned}
  - speaker: "Funmilayo"
    day: 2
    turns:
      - say: "Sorry, excuse the sniffing, my nose is just pouring today."
        expect: {act: suggest, matches: "tissue"}
  - speaker: "Rhona"
    day: 3
    turns:
      - say: "My cold's finally cleared up, I can breathe again."
        expect: {not_act: suggest}
