name: Pre-taught problem without a solution is completed by a visitor
description: >
  The `knowledge` key teaches a problem and its cause with no solution (the solution is left out).
  Rita states the problem: the robot says what it knows and asks whether it can be solved; she
  teaches the solution, and Sven gets it suggested on day 2.
knowledge:
  - {problem: thirsty, cause: get a headache, context: [food_drink], taught_by: Olaf}
sessions:
  - speaker: Rita
    turns:
      - say: "Hi! I'm parched."
        expect: {act: ask_solvable, text: "I know that being parched can make you get a headache, but I do not know how to avoid it. Is it possible to solve this?"}
      - say: Yes, absolutely.
        expect: {act: ask_solution, text: "How?"}
      - say: Buy a bottle of water at the kiosk.
        expect: {act: learned}
  - speaker: Sven
    day: 2
    turns:
      - say: I am SO thirsty.
        expect:
          act: suggest
          cause: get a headache
          solution: buy a bottle of water at the kiosk
          text: In order to avoid getting a headache, you should buy a bottle of water at the kiosk.
      - say: Why?
        expect: {act: explain, matches: "Olaf told me on 14 December 2026.*Rita told me on 14 December 2026"}
expect_knowledge:
  - {problem: thirsty, cause: get a headache, solution: buy a bottle of water at the kiosk}
