# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Valentina teaches stepping back when the axe bounces, Keith benefits
description: >
  Axe-throwing lanes. Day 1 a Colombian speaker teaches that the axe keeps bouncing off the
  target and could hit somebody, and that you take one step back before you throw. Day 2 a
  lorry driver on his break says the axe "just bounces straight back off the board". Day 3
  someone typing in ALL CAPS has the axe STUCK in the board: a different problem.
sessions:
  - speaker: Valentina
    day: 1
    turns:
      - say: "Ay, qué pereza, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, yes, a little."
        expect: {act: ask_problem}
      - say: "The axe keeps bouncing off the target."
        expect: {act: ask_why}
      - say: "It could hit somebody."
        expect: {act: ask_solvable}
      - say: "Sí, yes."
        expect: {act: ask_solution}
      - say: "Take one step back before you throw."
        expect: {act: learned}
  - speaker: Keith
    day: 2
    turns:
      - say: "Every time I chuck it, the axe just bounces straight back off the board."
        expect: {act: suggest, matches: "step back"}
      - say: "Cheers, nice one."
        expect: {act: welcome}
  - speaker: Kayleigh
    day: 3
    turns:
      - say: "THE AXE IS STUCK IN THE BOARD AND I CANT PULL IT OUT"
        expect: {not_act: suggest, not_matches: "step back"}
expect_knowledge:
  - {problem: "the axe keeps bouncing off the target", cause: "hit somebody", solution: "take one step back before you throw"}
