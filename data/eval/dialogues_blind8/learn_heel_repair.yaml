name: "Jean teaches the robot about a broken heel; Priya gets the suggestion; Nora's blister is a near miss"
description: >
  Blind suite (written 24 December 2026). Shoe repair. Day 2 is a snapped stiletto on the
  escalator; day 3 mentions a heel but the trouble is a blister, which a shoe repair does not fix.
sessions:
  - speaker: Jean
    day: 1
    turns:
      - say: "Honestly, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The heel has come off my boot."
        expect: {act: ask_why}
      - say: "I can't walk properly."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By taking it to the shoe repair kiosk by the bank."
        expect: {act: learned}
  - speaker: Priya
    day: 2
    turns:
      - say: "my stiletto's just snapped on the escalator lol, I'm stood here on one leg"
        expect: {act: suggest, matches: "repair"}
      - say: "thank you!"
        expect: {act: welcome}
  - speaker: Nora
    day: 3
    turns:
      - say: "I've got a massive blister on my heel from these new shoes"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "take it to the shoe repair kiosk by the bank"}
