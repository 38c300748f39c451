name: "Hen party: heels that hurt, and gel insoles"
description: >-
  Blind9 learning suite. Chantelle teaches problem, cause and solution on day 1 in the order of
  the background's example; Stacey states the same problem in other words on day 2 and must get
  the suggestion; Jade has a near miss on day 3 and must not.
sessions:
  - speaker: Chantelle
    day: 1
    turns:
      - say: "omg this is so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "My feet hurt from these heels."
        expect: {act: ask_why}
      - say: "I won't be able to dance tonight"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By buying gel insoles from the shoe shop."
        expect: {act: learned}
  - speaker: Stacey
    day: 2
    turns:
      - say: "these stilettos are crippling me already and we've not even started on the prosecco 😭"
        expect: {act: suggest, matches: "insole"}
      - say: "ur a legend, thanks"
        expect: {act: welcome}
  - speaker: Jade
    day: 3
    turns:
      - say: "the heel's snapped clean off my shoe"
        expect: {not_act: suggest}
