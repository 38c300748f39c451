name: Nothing to suggest - the teacher says it cannot be solved
sessions:
  - speaker: Bill
    turns:
      - say: The car park is completely full.
        expect: {act: ask_why}
      - say: I'll be late for my appointment.
        expect: {act: ask_solvable}
      - say: "No, not really."
        expect: {not_act: [ask_solution, suggest]}
  - speaker: Sandra
    day: 2
    turns:
      - say: There are no parking spaces anywhere.
        expect: {not_act: suggest}
