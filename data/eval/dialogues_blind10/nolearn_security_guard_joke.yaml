name: Dave the security guard answers "How?" with a joke; nothing is learned and Sandra the cleaner gets no suggestion
description: >
  Written blind (see README.md). Day 1 Dave, on a long security shift, says his feet are
  in agony and, asked how to solve it, jokes about marrying a millionaire. Day 2 Sandra,
  a cleaner, has the same trouble and must get no suggestion.
sessions:
  - speaker: Dave
    turns:
      - say: "Oh, this shift's a killer."
        expect: {act: ask_bothered}
      - say: "Yes, mate."
        expect: {act: ask_problem}
      - say: "My feet are in agony."
        expect: {act: ask_why}
      - say: "I've still got six hours of standing to do."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Marry a millionaire and never work again, ha ha!"
        expect: {not_act: learned}
  - speaker: Sandra
    day: 2
    turns:
      - say: "My feet are absolutely throbbing, I've been stood up all day."
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: marry a millionaire}
