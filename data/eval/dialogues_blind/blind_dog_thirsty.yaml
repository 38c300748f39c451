name: A thirsty dog, taught by its owner; another owner says "parched"
sessions:
  - speaker: Rob
    turns:
      - say: My dog is really thirsty.
        expect: {act: ask_why}
      - say: He could get ill in this heat.
        expect: {act: ask_solvable}
      - say: "Yeah"
        expect: {act: ask_solution}
      - say: Give him some water from the bowl outside the pet shop.
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: Our pup is parched 🐶
        expect: {act: suggest, matches: "water"}
      - say: Oh thanks!
        expect: {act: welcome}
