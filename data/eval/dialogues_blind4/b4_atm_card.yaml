name: Ahmed's card is swallowed by the cash machine, Linda's ATM eats her debit card
sessions:
  - speaker: Ahmed
    turns:
      - say: "The cash machine has swallowed my card!"
        expect: {act: ask_why}
      - say: "I can't pay for anything now"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "Call your bank straight away."
        expect: {act: learned}
  - speaker: Linda
    day: 2
    turns:
      - say: "The ATM just ate my debit card."
        expect: {act: suggest, matches: "bank"}
expect_knowledge:
  - {solution: "call your bank"}
