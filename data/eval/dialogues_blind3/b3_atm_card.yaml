name: Bill's card is swallowed by the cash machine; Maria's is eaten by the ATM
sessions:
  - speaker: Bill
    turns:
      - say: The cash machine has swallowed my card!
        expect: {act: ask_why}
      - say: I can't pay for anything now.
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: Call the bank, the number's on the machine.
        expect: {act: learned}
  - speaker: Maria
    day: 4
    turns:
      - say: Dang, the ATM ate my card.
        expect: {act: suggest, matches: "bank"}
