name: "Library corner: Nadia teaches borrowing a charger for a dying laptop, Joe benefits, Grace's flickering screen gets nothing"
description: >
  Written blind (see README.md). Day 3 is a different laptop problem.
sessions:
  - speaker: Nadia
    day: 1
    turns:
      - say: "I'm so stressed out."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My laptop battery is nearly dead."
        expect: {act: ask_why}
      - say: "I'll lose the essay I'm writing."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By borrowing a charger from the library desk."
        expect: {act: learned}
  - speaker: Joe
    day: 2
    turns:
      - say: "I'm on three percent on my laptop and I've got hours of work left to do."
        expect: {act: suggest, matches: "charg"}
      - say: "Cheers, thank you."
        expect: {act: welcome}
  - speaker: Grace
    day: 3
    turns:
      - say: "My laptop screen keeps flickering on and off."
        expect: {not_act: suggest}
