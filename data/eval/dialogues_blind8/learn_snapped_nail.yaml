name: "Shannon teaches the robot about a snapped nail; Tia gets the suggestion; Becca's nail grew back long ago"
description: >
  Blind suite (written 24 December 2026). Nail bar. Day 2 uses emoji and "broke off"; day 3 is
  the same trouble, over and last week.
sessions:
  - speaker: Shannon
    day: 1
    turns:
      - say: "ugh this is so annoying"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "I've snapped a nail."
        expect: {act: ask_why}
      - say: "It keeps catching on my jumper."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By getting the nail bar to file it down."
        expect: {act: learned}
  - speaker: Tia
    day: 2
    turns:
      - say: "omg my nail just broke off 😭 it's all jagged"
        expect: {act: suggest, matches: "nail bar|file"}
      - say: "ty!!"
        expect: {act: welcome}
  - speaker: Becca
    day: 3
    turns:
      - say: "I broke a nail last week but it's grown back now lol"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "get the nail bar to file it down"}
