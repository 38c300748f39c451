name: A way to solve it given when asked why is kept for the solution step, never stored as the cause
description: Issue 9, category 5. "By wearing a coat." answers how, not why.
sessions:
  - speaker: Max
    turns:
      - say: It is freezing.
        expect: {act: ask_why}
      - say: By wearing a coat.
        expect: {act: ask_why, not_act: learned, matches: "way to solve it.*why is freezing a problem"}
      - say: I will get cold.
        expect: {act: learned, text: "OK, good to know."}
  - speaker: Tina
    day: 2
    turns:
      - say: I am freezing.
        expect: {act: suggest, text: "In order to avoid getting cold, you should wear a coat."}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
expect_no_knowledge:
  - {cause: wear a coat}
