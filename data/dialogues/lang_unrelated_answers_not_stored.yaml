name: Unrelated answers to "How?" are never stored
sessions:
  - speaker: Pia
    turns:
      - say: The train is late.
        expect: {act: ask_why}
      - say: I won't catch my flight.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: The taxis are always busy.
        expect: {act: clarify, not_act: learned}
      - say: My coat is new.
        expect: {act: clarify, not_act: learned}
      - say: I don't know.
        expect: {act: sympathize}
expect_knowledge:
  - {problem: the train is late, cause: not catch my flight}
expect_no_knowledge:
  - {solution: the taxis are always busy}
  - {solution: my coat is new}
