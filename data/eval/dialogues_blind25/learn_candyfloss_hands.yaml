# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Remy teaches the robot at the popcorn and candy floss cart, Tyler benefits, Eeva gets no wrong suggestion"
description: >-
  Setting: popcorn and candy floss cart, Christmas Eve. Day 1: Remy (Cajun from Louisiana) follows the first example
  conversation and teaches 'hands sticky from candy floss' (cause 'everything I touch gets stuck to me', solution 'wipe your hands with a wet wipe'). Day 2: Tyler (twelve-year-old gamer)
  states the same problem in other words and must get the suggestion. Day 3: Eeva (Finnish speaker)
  says something alike (different problem (dry hands, not sticky)) and must not get it.
sessions:
  - speaker: "Remy"
    day: 1
    turns:
      - say: "Mais, look at dat mess, cher."
        expect: {act: ask_bothered}
      - say: "Yeah, you right."
        expect: {act: ask_problem}
      - say: "My hands all sticky from dis candy floss."
        expect: {act: ask_why}
      - say: "Everything I touch gets stuck to me."
        expect: {act: ask_solvable}
      - say: "Sure can."
        expect: {act: ask_solution}
      - say: "Wipe your hands with a wet wipe, cher."
        expect: {act: learned}
  - speaker: "Tyler"
    day: 2
    turns:
      - say: "ew my fingers r all gooey from the cotton candy"
        expect: {act: suggest, matches: "wipe"}
      - say: "ok thx"
        expect: {act: welcome}
  - speaker: "Eeva"
    day: 3
    turns:
      - say: "My hands are very dry and cracked from the cold wind."
        expect: {not_act: suggest, not_matches: "wipe"}
expect_knowledge:
  - {problem: "hands sticky from candy floss", cause: "everything I touch gets stuck to me", solution: "wipe your hands with a wet wipe"}
