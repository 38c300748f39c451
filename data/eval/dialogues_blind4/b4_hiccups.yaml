name: Tom's hiccups, Sam can't stop hiccuping
sessions:
  - speaker: Tom
    turns:
      - say: "I've got hiccups *hic*"
        expect: {act: ask_why}
      - say: "I can't talk properly and it's well embarrassing"
        expect: {act: ask_solvable}
      - say: "Yep"
        expect: {act: ask_solution}
      - say: "Drink a glass of water really slowly."
        expect: {act: learned}
  - speaker: Sam
    day: 3
    turns:
      - say: "I can't stop hiccuping lol"
        expect: {act: suggest, matches: "water"}
      - say: "ta"
        expect: {act: welcome}
expect_knowledge:
  - {solution: "drink a glass of water slowly"}
