name: A remark about someone else is never stored as the solution
description: '"My sister always knew what to do." answers nothing; the robot asks again.'
sessions:
  - speaker: Max
    turns:
      - say: It is freezing.
        expect: {act: ask_why}
      - say: I will get cold.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: My sister always knew what to do.
        expect: {act: clarify, not_act: learned, matches: "What could one do about it"}
      - say: Wear a warm coat.
        expect: {act: learned}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a warm coat}
expect_no_knowledge:
  - {solution: my sister always knew what to do}
  - {solution: know what to do}
