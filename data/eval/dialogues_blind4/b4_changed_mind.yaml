name: Nothing to learn - Sue starts a solution, then takes it back
sessions:
  - speaker: Sue
    turns:
      - say: "My feet are killing me."
        expect: {act: ask_why}
      - say: "I can barely walk back to the car."
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: "Soak them in... no, actually, forget it. Ignore me."
        expect: {not_act: [learned, suggest]}
  - speaker: Priti
    day: 2
    turns:
      - say: "My feet really hurt."
        expect: {not_act: suggest, not_matches: "soak"}
expect_no_knowledge:
  - {solution: "soak them"}
