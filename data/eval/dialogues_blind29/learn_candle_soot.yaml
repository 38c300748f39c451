# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Brenda teaches trimming the wick of a smoking candle, Gary benefits
description: >
  Candle shop, Christmas night. Day 1 a stroppy customer teaches that her candle keeps giving
  off black smoke, which leaves soot all over her ceiling, and that you trim the wick short
  before lighting it. Day 2 a man who swears mildly says his "bloody candle's smoking like a
  chimney". Day 3 a Moroccan speaker's candle does not smell of anything: a different problem.
sessions:
  - speaker: Brenda
    day: 1
    turns:
      - say: "Honestly. Unbelievable. Every single time."
        expect: {act: ask_bothered}
      - say: "Yes, obviously something's bothering me."
        expect: {act: ask_problem}
      - say: "This candle keeps giving off black smoke."
        expect: {act: ask_why}
      - say: "It leaves soot all over my ceiling."
        expect: {act: ask_solvable}
      - say: "Yes, obviously."
        expect: {act: ask_solution}
      - say: "Trim the wick short before you light it."
        expect: {act: learned}
  - speaker: Gary
    day: 2
    turns:
      - say: "My bloody candle's smoking like a chimney, black muck everywhere."
        expect: {act: suggest, matches: "trim"}
      - say: "Cheers, damn handy that."
        expect: {act: welcome}
  - speaker: Nadia
    day: 3
    turns:
      - say: "My candle, it does not smell of anything, even when it burns."
        expect: {not_act: suggest, not_matches: "trim"}
expect_knowledge:
  - {problem: "candle keeps giving off black smoke", cause: "leaves soot on my ceiling", solution: "trim the wick"}
