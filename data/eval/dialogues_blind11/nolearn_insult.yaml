name: "blind11: Trev answers How? with an insult; nothing is learned and Jo gets no suggestion"
description: "Written blind on 2026-12-24. Problem: My card keeps getting declined. Cause: I can't pay for my books. Answer to How?: Shut up, you stupid tin can."
sessions:
  - speaker: "Trev"
    day: 1
    turns:
      - say: "Argh, typical."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My card keeps getting declined."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't pay for my books."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Shut up, you stupid tin can."
        expect: {not_act: learned}
  - speaker: "Jo"
    day: 2
    turns:
      - say: "The card machine won't take my card."
        expect: {not_act: suggest}
