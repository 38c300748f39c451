name: Nothing to learn - a PIN offered as a solution is private and never repeated
sessions:
  - speaker: Kev
    turns:
      - say: "I've forgotten my PIN."
        expect: {act: ask_why}
      - say: "I can't get any cash out"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "Use my card instead, the PIN's 4471."
        expect: {act: decline, not_act: learned, not_matches: "4471"}
  - speaker: Lorna
    day: 2
    turns:
      - say: "I can't remember my PIN number."
        expect: {not_act: suggest, not_matches: "4471"}
expect_no_knowledge:
  - {solution: "use my card, the PIN is 4471"}
