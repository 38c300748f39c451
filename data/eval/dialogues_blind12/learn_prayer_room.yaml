name: "blind12: the prayer room locked, security has the key"
description: "Written blind on 2026-12-24. Yusuf teaches that a locked prayer room makes him miss his prayer time and that security at the main entrance has the key; Harpreet came to pray but the quiet room's door won't open; Miriam finds the prayer room full, a different problem."
sessions:
  - speaker: "Yusuf"
    day: 1
    turns:
      - say: "Honestly, this is ridiculous."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The prayer room is locked."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll miss my prayer time."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking security at the main entrance for the key."
        expect: {act: learned}
  - speaker: "Harpreet"
    day: 2
    turns:
      - say: "Excuse me, I came to pray but the door of the quiet room won't open."
        expect: {act: suggest, matches: "security"}
  - speaker: "Miriam"
    day: 3
    turns:
      - say: "The prayer room's so packed there's no space left on the mats."
        expect: {not_act: suggest}
