name: A joke given as the way to solve it is not learned, and a laughing trouble still is one
sessions:
  - speaker: Nina
    turns:
      - say: It's bucketing down out there.
        expect: {act: ask_why}
      - say: I'll get soaked walking to the bus stop.
        expect: {act: ask_solvable}
      - say: "yeah defo"
        expect: {act: ask_solution}
      - say: Become a fish 🐟😂
        expect: {not_act: learned}
      - say: Buy a poncho from the shop by the exit.
        expect: {act: learned}
  - speaker: Ola
    day: 2
    turns:
      - say: "It's raining so hard lol"
        expect: {act: suggest, matches: "poncho", not_matches: "fish"}
expect_knowledge:
  - {solution: buy a poncho from the shop by the exit}
