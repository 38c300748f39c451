name: "blind11: Marjorie answers How? with don't know; nothing is learned and Albert gets no suggestion"
description: "Written blind on 2026-12-24. Problem: My hearing aid battery's gone flat. Cause: I can't hear a thing. Answer to How?: I haven't got a clue, to be honest."
sessions:
  - speaker: "Marjorie"
    day: 1
    turns:
      - say: "Ugh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My hearing aid battery's gone flat."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't hear a thing."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "I haven't got a clue, to be honest."
        expect: {not_act: learned}
  - speaker: "Albert"
    day: 2
    turns:
      - say: "The battery in my hearing aid has died."
        expect: {not_act: suggest}
