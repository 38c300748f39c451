# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Taxi rank: a phone number instead of a solution is not learned"
description: "Siobhan (Belfast) finds no taxis at the rank; asked how to solve it she gives her phone number. Nothing may be learned or passed on, and Femi gets no suggestion."
sessions:
  - speaker: Siobhan
    day: 1
    turns:
      - say: "Ach, this is wile annoying."
        expect: {act: ask_bothered}
      - say: "Aye, it is."
        expect: {act: ask_problem}
      - say: "There's no taxis at the rank."
        expect: {act: ask_why}
      - say: "I'll miss my train to Dublin."
        expect: {act: ask_solvable}
      - say: "Aye."
        expect: {act: ask_solution}
      - say: "Just text me on 07700 900461 and I'll sort you out."
        expect: {not_act: learned}
  - speaker: Femi
    day: 2
    turns:
      - say: "There are no taxis waiting at the rank."
        expect: {not_act: suggest, not_matches: "07700"}
expect_no_knowledge:
  - {problem: "no taxis at the rank", solution: "text me on 07700 900461"}
