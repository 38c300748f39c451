name: "\"I don't know\" is not a cause"
description: >
  Kim lost her keys but cannot say why that is a problem: the robot accepts it and stores nothing.
  Later she knows the cause but not the solution: the cause is kept, no solution is stored.
sessions:
  - speaker: Kim
    turns:
      - say: I lost my keys.
        expect: {act: ask_why}
      - say: Um... I don't know.
        expect: {act: sympathize, text: "That is all right. If you find out why, tell me."}
      - say: I lost my keys!
        expect: {act: ask_why}
      - say: Because I can't get into my flat.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: no idea, honestly
        expect: {act: sympathize}
expect_knowledge:
  - {problem: lose my keys}
expect_no_knowledge:
  - {cause: I don't know}
  - {solution: no idea}
  - {problem: lose my keys, solution: know}
