name: Iris's nan feels faint but Iris leaves before saying how to help; nothing is suggested
sessions:
  - speaker: Iris
    turns:
      - say: My nan's feeling faint.
        expect: {act: ask_why}
      - say: She might fall over.
        expect: {act: ask_solvable}
      - say: Sorry, our taxi's here, got to run. Bye!
        expect: {act: goodbye, not_act: [learned, ask_solution]}
  - speaker: Pete
    day: 2
    turns:
      - say: My grandma feels faint.
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: "our taxi's here"}
