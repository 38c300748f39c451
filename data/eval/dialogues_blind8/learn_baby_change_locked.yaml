name: "Marcus (twins in a double buggy) teaches the robot about the locked baby change; Chloe gets the suggestion; Ade finds it open again"
description: >
  Blind suite (written 24 December 2026). Baby changing room. Day 2 says "baby change downstairs"
  and "door's locked"; day 3 is the same trouble already over.
sessions:
  - speaker: Marcus
    day: 1
    turns:
      - say: "Oh this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The baby changing room on the ground floor is locked."
        expect: {act: ask_why}
      - say: "I can't change the twins' nappies."
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "By using the changing room on level one next to the lifts."
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: "can't get into the baby change downstairs, the door's locked and she really needs a clean nappy"
        expect: {act: suggest, matches: "level one|lifts?"}
      - say: "thanks, you're a star"
        expect: {act: welcome}
  - speaker: Ade
    day: 3
    turns:
      - say: "the baby change downstairs was locked earlier but it's open again now"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "use the changing room on level one next to the lifts"}
