name: Nadia finds the lift broken; Kevin says the elevator is out of order
sessions:
  - speaker: Nadia
    turns:
      - say: It is so annoying.
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: The lift is broken.
        expect: {act: ask_why}
      - say: I can't get the pushchair upstairs.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Take the service lift next to the bookshop.
        expect: {act: learned}
  - speaker: Kevin
    day: 2
    turns:
      - say: The elevator's out of order.
        expect: {act: suggest, matches: "service lift"}
