# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Bus stop outside the mall: bus cancelled, take the tram"
description: "Winston (Jamaican English) teaches that a cancelled bus makes him late for work and the tram across the road gets you there; Sarah's bus has been cancelled; Gethin's bus was cancelled yesterday but came today (trouble over)."
sessions:
  - speaker: Winston
    day: 1
    turns:
      - say: "Bwoy, dis ting a stress mi out, yuh know."
        expect: {act: ask_bothered}
      - say: "Yes man."
        expect: {act: ask_problem}
      - say: "My bus is cancelled."
        expect: {act: ask_why}
      - say: "I will be late for work."
        expect: {act: ask_solvable}
      - say: "Yes man, for sure."
        expect: {act: ask_solution}
      - say: "Take the tram from across the road."
        expect: {act: learned}
  - speaker: Sarah
    day: 2
    turns:
      - say: "Oh no, they've cancelled my bus!"
        expect: {act: suggest, matches: "tram"}
      - say: "Thank you so much."
        expect: {act: welcome}
  - speaker: Gethin
    day: 3
    turns:
      - say: "My bus was cancelled yesterday, but today it turned up on time."
        expect: {not_act: suggest, not_matches: "tram"}
expect_knowledge:
  - {problem: "bus is cancelled", cause: "late for work", solution: "take the tram from across the road"}
