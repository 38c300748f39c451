name: Wendy's trainers are sold out and it cannot be solved; no solution is learned or suggested
sessions:
  - speaker: Wendy
    turns:
      - say: The shop's sold out of the trainers I wanted.
        expect: {act: ask_why}
      - say: It's my son's birthday tomorrow.
        expect: {act: ask_solvable}
      - say: "No, they're not getting any more in."
        expect: {act: sympathize, not_act: [ask_solution, suggest]}
  - speaker: Neil
    day: 2
    turns:
      - say: They've got no trainers left in my size.
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: "they're not getting any more in"}
