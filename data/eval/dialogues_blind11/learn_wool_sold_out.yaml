name: "blind11: Brenda teaches about \"The wool I need has sold out.\"; Anjali benefits, Pat (near miss) does not"
description: "Written blind on 2026-12-24. Setting: craft and fabric shop. Teacher: Brenda, knitting for her grandson. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Brenda"
    day: 1
    turns:
      - say: "Well, that's just great."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The wool I need has sold out."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't finish my grandson's jumper."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By ordering it online for next-day delivery."
        expect: {act: learned}
  - speaker: "Anjali"
    day: 2
    turns:
      - say: "They are not having even one ball of my yarn left on the shelf."
        expect: {act: suggest, matches: "online"}
  - speaker: "Pat"
    day: 3
    turns:
      - say: "This wool I bought is making my hands itch."
        expect: {not_act: suggest}
