# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Graham answers How? with a question back; nothing is learned and Gloria is not asked about Leicester"
description: "Stamp and coin collectors stall. An overly precise engineer's copper pennies have green corrosion; the answer to How? is a question back (any coin dealers in Leicester?). A Bajan grandmother with green, crusty pennies next day must not get it."
sessions:
  - speaker: "Graham"
    day: 1
    turns:
      - say: "Well, this is sub-optimal."
        expect: {act: ask_bothered}
      - say: "Affirmative. Yes."
        expect: {act: ask_problem}
      - say: "Several of my old copper pennies have developed green corrosion."
        expect: {act: ask_why}
      - say: "They will lose approximately half of their resale value."
        expect: {act: ask_solvable}
      - say: "Yes, in principle."
        expect: {act: ask_solution}
      - say: "Do you know any coin dealers in Leicester?"
        expect: {not_act: learned}
  - speaker: "Gloria"
    day: 2
    turns:
      - say: "Me old pennies from de biscuit tin gone all green an crusty, darlin."
        expect: {not_act: suggest, not_matches: "Leicester"}
expect_no_knowledge:
  - {problem: "old copper pennies have green corrosion", solution: "coin dealers in Leicester"}
  - {solution: "coin dealers in Leicester"}
  - {solution: "Do you know any coin dealers in Leicester?"}
