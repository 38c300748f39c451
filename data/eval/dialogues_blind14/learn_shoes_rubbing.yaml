name: "blind14 shoe shop: new shoes rubbing the heel, a plaster on it"
description: >-
  Written blind on 2026-12-24. Kerry, limping out of the shoe shop, teaches that new
  shoes rubbing your heel give you blisters and that a plaster on the heel helps.
  On day 2 Gareth, in new boots, says it his own way and must be offered the plaster.
  On day 3 Sandra's boot has lost its heel (the shoe's heel, not her foot's), a
  different problem, and must not get the plaster.
sessions:
  - speaker: Kerry
    day: 1
    turns:
      - say: "Honestly, what a pain."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My new shoes are rubbing my heel."
        expect: {act: ask_why}
      - say: "I'll get blisters."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting a plaster on the back of your heel."
        expect: {act: learned}
  - speaker: Gareth
    day: 2
    turns:
      - say: "These boots have been chafing the back of my foot all morning."
        expect: {act: suggest, matches: "plaster"}
      - say: "Cheers, thank you."
        expect: {act: welcome}
  - speaker: Sandra
    day: 3
    turns:
      - say: "The heel's come clean off my boot."
        expect: {not_act: suggest, not_matches: "plaster"}
expect_knowledge:
  - {solution: "put a plaster on the back of your heel"}
