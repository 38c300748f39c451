name: A condition and its consequence in one sentence - stored, then the robot asks for a way
sessions:
  - speaker: Jo
    turns:
      - say: When I'm tired I get grumpy.
        expect: {act: ask_solvable, text: "So being tired can make you get grumpy. Is it possible to solve this?"}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Have a nap on a bench.
        expect: {act: learned}
  - speaker: Kim
    day: 2
    turns:
      - say: I'm exhausted.
        expect: {act: suggest, solution: have a nap on a bench}
expect_knowledge:
  - {problem: tired, cause: get grumpy, solution: have a nap on a bench}
