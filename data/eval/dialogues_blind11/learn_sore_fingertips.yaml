name: "blind11: Dev teaches about \"My fingertips are sore from the steel guitar strings.\"; Lindsay benefits, Sam (near miss) does not"
description: "Written blind on 2026-12-24. Setting: music and instrument shop. Teacher: Dev, trying guitars. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Dev"
    day: 1
    turns:
      - say: "Argh, typical."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My fingertips are sore from the steel guitar strings."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't keep practising."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By switching to a nylon-string guitar."
        expect: {act: learned}
  - speaker: "Lindsay"
    day: 2
    turns:
      - say: "The ends of my fingers are raw from playing that acoustic."
        expect: {act: suggest, matches: "nylon"}
  - speaker: "Sam"
    day: 3
    turns:
      - say: "I've trapped my finger in the lid of the guitar case."
        expect: {not_act: suggest}
