name: "Baby-changing room: Tom teaches the family toilet when the changing table is broken, Kemi benefits, Ryan's empty nappy-bag machine gets nothing"
description: >
  Written blind (see README.md). Day 3 is a different baby-change problem.
sessions:
  - speaker: Tom
    day: 1
    turns:
      - say: "Oh, this is rubbish."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The changing table in the baby room is broken."
        expect: {act: ask_why}
      - say: "I'll have to change him on the floor."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the family toilet on the first floor, it has a new table."
        expect: {act: learned}
  - speaker: Kemi
    day: 2
    turns:
      - say: "The fold-down nappy shelf has snapped off the wall in the baby change."
        expect: {act: suggest, matches: "family"}
      - say: "Thank you!"
        expect: {act: welcome}
  - speaker: Ryan
    day: 3
    turns:
      - say: "The nappy bag machine in the baby change is empty."
        expect: {not_act: suggest}
