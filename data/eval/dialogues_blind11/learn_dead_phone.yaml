name: "blind11: Callum teaches about \"My phone's dead.\"; Aisha benefits, Joe (near miss) does not"
description: "Written blind on 2026-12-24. Setting: a teenager on his first job, end of shift. Teacher: Callum, teenager on a first job. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Callum"
    day: 1
    turns:
      - say: "Ugh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "My phone's dead."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't ring my mum to pick me up."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By borrowing a charger from the information desk."
        expect: {act: learned}
  - speaker: "Aisha"
    day: 2
    turns:
      - say: "my mobiles got no battery left at all 😩"
        expect: {act: suggest, matches: "charg"}
  - speaker: "Joe"
    day: 3
    turns:
      - say: "I've dropped my phone and cracked the screen."
        expect: {not_act: suggest}
