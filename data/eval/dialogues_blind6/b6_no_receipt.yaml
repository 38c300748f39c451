name: Carol lost her receipt for a return, Nadia gets the banking-app tip; Jim's worn trainers do not
description: Blind set 6. Shopping and returns; the near miss is a return refused for another reason.
sessions:
  - speaker: Carol
    turns:
      - say: "I want to take these jeans back but I've lost the receipt"
        expect: {act: ask_why}
      - say: "the shop won't give me my money back without it"
        expect: {act: ask_solvable}
      - say: "yes I think so"
        expect: {act: ask_solution}
      - say: "show them the payment on your banking app, they'll take that as proof"
        expect: {act: learned}
  - speaker: Nadia
    day: 2
    turns:
      - say: "I need to return a top but I've lost my receipt"
        expect: {act: suggest, matches: "bank"}
  - speaker: Jim
    day: 2
    turns:
      - say: "they won't take my trainers back because I've worn them"
        expect: {not_act: suggest, not_matches: "bank"}
