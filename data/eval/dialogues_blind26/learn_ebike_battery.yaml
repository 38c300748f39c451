# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Tyler teaches swapping a dead e-bike battery at the dock; Solveig gets it; a dead phone battery does not"
description: >
  Electric bike hire. A Californian surfer teaches that when the bike battery is dead he'll have
  to pedal it up the hill, and that one swaps it at the charging dock. On day 2 a Norwegian says
  the electric bike has no power left. On day 3 a Trinidadian's phone battery is dead so he can't
  open the bike app: same words, different problem.
sessions:
  - speaker: Tyler
    day: 1
    turns:
      - say: "Duuude, this is so not chill."
        expect: {act: ask_bothered}
      - say: "Yeah, totally."
        expect: {act: ask_problem}
      - say: "The bike battery is dead."
        expect: {act: ask_why}
      - say: "I'll have to pedal it up the hill."
        expect: {act: ask_solvable}
      - say: "For sure, man."
        expect: {act: ask_solution}
      - say: "Swap it at the charging dock."
        expect: {act: learned}
  - speaker: Solveig
    day: 2
    turns:
      - say: "This electric bike has no power left, the display shows empty."
        expect: {act: suggest, matches: "swap"}
      - say: "Takk, thank you very much."
        expect: {act: welcome}
  - speaker: Marlon
    day: 3
    turns:
      - say: "Meh phone battery dead, I cyah open the bike app."
        expect: {not_act: suggest, not_matches: "swap"}
expect_knowledge:
  - {problem: "bike battery is dead", cause: "pedal it up the hill", solution: "swap it at the charging dock"}
