# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Valentina teaches the robot at the ice-cream parlour, Shirin benefits, Gus gets no wrong suggestion"
description: >-
  Setting: ice-cream parlour, Christmas Eve. Day 1: Valentina (Colombian speaker) follows the first example
  conversation and teaches 'ice cream dripping down my hand' (cause 'sleeve will get sticky', solution 'ask for a paper cup under the cone'). Day 2: Shirin (Iranian speaker)
  states the same problem in other words and must get the suggestion. Day 3: Gus (man who answers in short fragments)
  says something alike (different problem (too hard, not melting)) and must not get it.
sessions:
  - speaker: "Valentina"
    day: 1
    turns:
      - say: "Ay, no, qué desastre."
        expect: {act: ask_bothered}
      - say: "Sí, yes."
        expect: {act: ask_problem}
      - say: "My ice cream is dripping all down my hand."
        expect: {act: ask_why}
      - say: "My sleeve will get all sticky."
        expect: {act: ask_solvable}
      - say: "Yes, for sure."
        expect: {act: ask_solution}
      - say: "Ask for a paper cup to hold under the cone."
        expect: {act: learned}
  - speaker: "Shirin"
    day: 2
    turns:
      - say: "The ice cream is melting over my fingers, very fast."
        expect: {act: suggest, matches: "cup"}
      - say: "Merci, thank you."
        expect: {act: welcome}
  - speaker: "Gus"
    day: 3
    turns:
      - say: "Ice cream. Too hard. Spoon bends."
        expect: {not_act: suggest, not_matches: "cup"}
expect_knowledge:
  - {problem: "ice cream dripping down my hand", cause: "sleeve will get sticky", solution: "ask for a paper cup under the cone"}
