name: Nothing to suggest - the teacher leaves before giving a solution
sessions:
  - speaker: Wendy
    turns:
      - say: The toilets on this floor are filthy.
        expect: {act: ask_why}
      - say: Sorry, my bus is here, gotta go. Bye!
        expect: {act: goodbye, not_act: [ask_solvable, ask_solution, learned]}
  - speaker: Omar
    day: 2
    turns:
      - say: The loos are disgusting.
        expect: {not_act: suggest}
