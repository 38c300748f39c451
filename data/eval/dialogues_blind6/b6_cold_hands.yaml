name: Bev's hands are frozen, Stan gets the gloves tip; Leah's sticky hands do not
description: Blind set 6. Cold at the entrance; the near miss is another hands problem.
sessions:
  - speaker: Bev
    turns:
      - say: "my hands are absolutely frozen, I can't feel my fingers"
        expect: {act: ask_why}
      - say: "I can't even get my purse open to pay"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "get yourself some gloves, the market stall by the entrance does them for a fiver"
        expect: {act: learned}
  - speaker: Stan
    day: 2
    turns:
      - say: "My hands are so cold"
        expect: {act: suggest, matches: "glove"}
      - say: "Thanks very much."
        expect: {act: welcome}
  - speaker: Leah
    day: 2
    turns:
      - say: "ugh my hands are all sticky from that doughnut"
        expect: {not_act: suggest, not_matches: "glove"}
