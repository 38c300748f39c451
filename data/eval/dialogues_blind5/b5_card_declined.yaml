name: Neil's card keeps getting declined, Aisha's rejected card gets "ring your bank"; Jo whose card works again gets nothing
description: Blind set 5. Payments; the near miss is the same trouble, already over.
sessions:
  - speaker: Neil
    turns:
      - say: "my card keeps getting declined"
        expect: {act: ask_why}
      - say: "cos I cant pay for my shopping obviously"
        expect: {act: ask_solvable}
      - say: "yep"
        expect: {act: ask_solution}
      - say: "Ring your bank, they've probably blocked it for fraud"
        expect: {act: learned}
  - speaker: Aisha
    day: 2
    turns:
      - say: "The card machine keeps rejecting my card"
        expect: {act: suggest, matches: "bank"}
  - speaker: Jo
    day: 2
    turns:
      - say: "my card got declined earlier but it's working fine now"
        expect: {not_act: suggest, not_matches: "ring"}
