name: "Mrs Okafor teaches about an empty cash machine, Ravi benefits, Lisa's swallowed card is different"
description: "Cash machine. Paraphrase in Indian English; near miss is a swallowed card (cashback would need the card anyway). Written blind, 2026-12-24."
sessions:
  - speaker: "Mrs Okafor"
    day: 1
    turns:
      - say: "Oh, for goodness' sake."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The cash machine has run out of money."
        expect: {act: ask_why}
      - say: "I will not be able to pay the market stalls."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting cashback at the supermarket till."
        expect: {act: learned}
  - speaker: "Ravi"
    day: 2
    turns:
      - say: "This ATM is empty only, it is not having any money inside."
        expect: {act: suggest, matches: "cashback"}
      - say: "Thank you so much, very helpful."
        expect: {act: welcome}
  - speaker: "Lisa"
    day: 3
    turns:
      - say: "The cash machine has swallowed my card."
        expect: {not_act: suggest, not_matches: "cashback"}
expect_knowledge:
  - {solution: "get cashback at the supermarket till"}
