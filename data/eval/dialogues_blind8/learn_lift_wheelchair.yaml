name: "Sunita (wheelchair user) teaches the robot about the broken lift; Harold (walking frame) gets the suggestion; Kim's lift is fixed"
description: >
  Blind suite (written 24 December 2026). Access. Day 2 is an older, formal speaker with a walking
  frame who says "elevator" and "broken"; day 3 is the same trouble already over.
sessions:
  - speaker: Sunita
    day: 1
    turns:
      - say: "This is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The lift to the top floor is out of order."
        expect: {act: ask_why}
      - say: "I can't get my wheelchair up to the optician."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking security to take you up in the goods lift."
        expect: {act: learned}
  - speaker: Harold
    day: 2
    turns:
      - say: "Excuse me, the elevator appears to be broken, and I simply cannot manage the stairs with this frame."
        expect: {act: suggest, matches: "goods lift|security"}
      - say: "Thank you, that is most kind."
        expect: {act: welcome}
  - speaker: Kim
    day: 3
    turns:
      - say: "the lift was out of order this morning but they've got it going again"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "ask security to take you up in the goods lift"}
