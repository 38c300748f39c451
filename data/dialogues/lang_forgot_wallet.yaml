name: Forgetting and losing things are problems (wallet, dismay openers)
sessions:
  - speaker: Ian
    turns:
      - say: Oh no, I forgot my wallet.
        expect: {act: ask_why, matches: "forgetting your wallet"}
      - say: I can't pay for the parking.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Pay with your phone at the machine.
        expect: {act: learned}
  - speaker: Jo
    day: 2
    turns:
      - say: Oops, I've forgotten my wallet.
        expect: {act: suggest, solution: pay with your phone at the machine}
