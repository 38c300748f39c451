# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Imran teaches less line on the reel for tangles, Florian benefits
description: >
  Fishing tackle shop. Day 1 a Pakistani speaker teaches that his fishing line gets tangled
  every time, so he wastes half the day untangling it, and that you put less line on the reel.
  Day 2 an Austrian says his line "keeps knotting itself into a bird's nest". Day 3 a Punjabi
  speaker's line has SNAPPED: a different problem.
sessions:
  - speaker: Imran
    day: 1
    turns:
      - say: "Yaar, what is this, so frustrating."
        expect: {act: ask_bothered}
      - say: "Yes, yes, there is something."
        expect: {act: ask_problem}
      - say: "My fishing line is getting tangled every time."
        expect: {act: ask_why}
      - say: "I am wasting half the day untangling it."
        expect: {act: ask_solvable}
      - say: "Yes, definitely."
        expect: {act: ask_solution}
      - say: "By putting less line on the reel."
        expect: {act: learned}
  - speaker: Florian
    day: 2
    turns:
      - say: "My line keeps knotting itself into a big bird's nest."
        expect: {act: suggest, matches: "less line"}
      - say: "Danke, thanks a lot."
        expect: {act: welcome}
  - speaker: Harjit
    day: 3
    turns:
      - say: "My fishing line has snapped, ji, the big fish took my hook and everything."
        expect: {not_act: suggest, not_matches: "less line"}
expect_knowledge:
  - {problem: "fishing line is getting tangled", cause: "wasting half the day untangling it", solution: "put less line on the reel"}
