name: Tiredness after shopping
description: >
  Jana is exhausted from shopping: her feet will hurt. A bench helps. Later Karl, who says he is
  tired, is told to sit down on a bench.
sessions:
  - speaker: Jana
    turns:
      - say: I'm exhausted.
        expect: {act: ask_why}
      - say: My feet are going to hurt.
        expect: {act: ask_solvable}
      - say: Yes, of course.
        expect: {act: ask_solution}
      - say: Sit down on a bench for a while.
        expect: {act: learned}
      - say: Thank you, bye!
        expect: {act: [welcome, goodbye]}
  - speaker: Karl
    day: 2
    turns:
      - say: Hello.
        expect: {act: chat}
      - say: Honestly, I'm so exhausted.
        expect: {act: suggest, solution: sit down on a bench, text: "In order to avoid your feet hurting, you should sit down on a bench."}
expect_knowledge:
  - {problem: exhausted, solution: sit down on a bench}
