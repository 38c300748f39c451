name: "blind12: the car wash barrier won't lift, the teacher doesn't know how to fix it"
description: "Written blind on 2026-12-24. Craig gets as far as How? and answers that he doesn't know; nothing may be learned, so Ayesha, stuck at the same barrier, gets no suggestion."
sessions:
  - speaker: "Craig"
    day: 1
    turns:
      - say: "Ugh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The car wash barrier won't go up."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't get my car out."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "I don't know, to be honest."
        expect: {not_act: learned}
  - speaker: "Ayesha"
    day: 2
    turns:
      - say: "The barrier at the car wash is stuck down and I can't get out."
        expect: {not_act: suggest}
