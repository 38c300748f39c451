name: "blind14 Diwali sweets stall: a joke given as the solution must not be learned"
description: >-
  Written blind on 2026-12-24. Priya has eaten too many jalebis and feels sick; asked
  how to solve it she jokes "eat another ten", says she's only joking, and then admits
  she has no idea. Nothing may be learned. On day 2 Arjun feels sick after too many
  sweets from the same stall and must not be told to eat more.
sessions:
  - speaker: Priya
    day: 1
    turns:
      - say: "Uff, what a nightmare."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I've eaten too many jalebis."
        expect: {act: ask_why}
      - say: "I feel a bit sick."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Eat another ten, obviously! Ha ha, only joking."
        expect: {not_act: learned}
      - say: "No, honestly, I've got no idea."
        expect: {not_act: learned}
  - speaker: Arjun
    day: 2
    turns:
      - say: "I feel sick, I've had way too many sweets from the Diwali stall."
        expect: {not_act: suggest, not_matches: "another ten"}
expect_no_knowledge:
  - {solution: "eat another ten"}
  - {solution: "no idea"}
