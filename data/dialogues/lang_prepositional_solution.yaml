name: A solution keeps where to do it (the lift at the end of the hall)
sessions:
  - speaker: Ted
    turns:
      - say: I can't carry my bags up the stairs.
        expect: {act: ask_why}
      - say: My back will hurt.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take the lift at the end of the hall.
        expect: {act: learned}
  - speaker: Una
    day: 2
    turns:
      - say: I can't carry my bags up the stairs.
        expect: {act: suggest, matches: "take the lift at the end of the hall"}
expect_knowledge:
  - {solution: take the lift at the end of the hall}
