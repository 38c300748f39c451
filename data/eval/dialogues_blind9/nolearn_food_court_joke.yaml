name: "Food court at the lunchtime rush: the teacher's answer is a joke"
description: >-
  Blind9 no-learning suite. Kieran's answer to "How?" is a joke; the robot must not
  say that it learned, and Ella with the same problem on day 2 must not get a suggestion.
sessions:
  - speaker: Kieran
    day: 1
    turns:
      - say: "ugh so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "There's nowhere to sit in the food court."
        expect: {act: ask_why}
      - say: "my chips are going cold"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "just sit on someone's head lol, only joking"
        expect: {not_act: learned}
  - speaker: Ella
    day: 2
    turns:
      - say: "not a single free table anywhere, this place is rammed"
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: "sit on someone's head"}
