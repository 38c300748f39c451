name: "blind11: Megan teaches about \"I'm really nervous about my interview.\"; Tyrone benefits, Ellen (near miss) does not"
description: "Written blind on 2026-12-24. Setting: job fair. Teacher: Megan, a teenager at her first job fair. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Megan"
    day: 1
    turns:
      - say: "Ugh, seriously."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "I'm really nervous about my interview."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll go blank."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By taking slow deep breaths."
        expect: {act: learned}
  - speaker: "Tyrone"
    day: 2
    turns:
      - say: "I'm bricking it, bruv, I've got a job interview at the fair in five minutes."
        expect: {act: suggest, matches: "breath"}
  - speaker: "Ellen"
    day: 3
    turns:
      - say: "My interview is at ten but I can't find the room."
        expect: {not_act: suggest}
