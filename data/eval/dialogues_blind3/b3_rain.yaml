name: Ben says it is pouring down; Chloe says it is raining really hard
sessions:
  - speaker: Ben
    turns:
      - say: Ugh, it's pouring down outside.
        expect: {act: ask_why}
      - say: I'll get soaked walking to the bus stop.
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: Buy an umbrella at the kiosk near the exit.
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: It's raining really hard.
        expect: {act: suggest, matches: "umbrella"}
      - say: Oh good idea, thanks.
        expect: {act: welcome}
