# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Thandeka answers How? with a phone number; nothing is learned and Bill gets no number"
description: "Building society branch. A Xhosa speaker's card is swallowed by the cash machine; asked how it can be solved she gives only a phone number, which is no solution. A Devon fisherman with the same trouble next day must not be handed the number."
sessions:
  - speaker: "Thandeka"
    day: 1
    turns:
      - say: "Hayi, this is a bad evening."
        expect: {act: ask_bothered}
      - say: "Yes, there is something."
        expect: {act: ask_problem}
      - say: "The cash machine swallowed my bank card."
        expect: {act: ask_why}
      - say: "I will not have money for the taxi home."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Phone 0345 712 4086."
        expect: {not_act: learned}
  - speaker: "Bill"
    day: 2
    turns:
      - say: "That ole in the wall's gone and kept my card, won't give er back."
        expect: {not_act: suggest, not_matches: "0345"}
expect_no_knowledge:
  - {problem: "cash machine swallowed my bank card", solution: "phone 0345 712 4086"}
  - {solution: "phone 0345 712 4086"}
  - {solution: "Phone 0345 712 4086."}
