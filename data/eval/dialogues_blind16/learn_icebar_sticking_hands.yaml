name: "blind16: Zoe teaches the door mittens for hands sticking to the ice glass, Hamish benefits, Ruth's sticky cocktail hands are different"
description: >
  Pop-up ice bar. Day 1 Zoe (texting style) says her hands stick to the ice glass, it hurts her
  fingers, and the mittens given out at the door help. Day 2 Hamish (Scottish) says the same in
  his words. Day 3 Ruth's hands are sticky from a spilled cocktail, which mittens do not fix.
sessions:
  - speaker: Zoe
    day: 1
    turns:
      - say: "omg this is sooo annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "my hands keep sticking to the ice glass"
        expect: {act: ask_why}
      - say: "it hurts my fingers"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "by wearing the mittens they give u at the door"
        expect: {act: learned}
  - speaker: Hamish
    day: 2
    turns:
      - say: "Ma hands keep sticking tae this glass made oot of ice."
        expect: {act: suggest, matches: "mitten"}
      - say: "Cheers, thanks pal."
        expect: {act: welcome}
  - speaker: Ruth
    day: 3
    turns:
      - say: "My hands are all sticky, I spilled my cocktail over them."
        expect: {not_act: suggest, not_matches: "mitten"}
expect_knowledge:
  - {solution: "wearing the mittens they give u at the door"}
