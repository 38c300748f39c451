# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Yadira learns about the bouncy castle queue, Hannah benefits, Kai's queue is already over"
description: >
  Bouncy castle. A Puerto Rican speaker teaches that the long line for the bouncy castle makes the
  kids cranky, solved by taking a numbered ticket at the desk and coming back at your time. A
  pregnant mum finds a massive queue for the inflatable castle; a bored eleven-year-old's queue is
  over (they got straight on).
sessions:
  - speaker: Yadira
    day: 1
    turns:
      - say: "Ay, Dios mio, this is too much for me."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "The line for the bouncy castle is so long."
        expect: {act: ask_why}
      - say: "The kids get cranky waiting."
        expect: {act: ask_solvable}
      - say: "Yes, for sure."
        expect: {act: ask_solution}
      - say: "Take a numbered ticket at the desk and come back at your time."
        expect: {act: learned}
  - speaker: Hannah
    day: 2
    turns:
      - say: "There's a massive queue for the inflatable castle and the boys are losing it."
        expect: {act: suggest, matches: "ticket"}
      - say: "Oh brilliant, thank you."
        expect: {act: welcome}
  - speaker: Kai
    day: 3
    turns:
      - say: "the bouncy castle queue was huge before but then we got straight on so whatever"
        expect: {not_act: suggest, not_matches: "ticket"}
expect_knowledge:
  - {problem: "the line for the bouncy castle is long", cause: "the kids get cranky", solution: "take a numbered ticket"}
