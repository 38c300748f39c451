# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Noa learns about blurry eyes after the eye test drops, Sam benefits, Clive's lost glasses are different"
description: >
  Eye test booth. An Israeli speaker teaches that eye test drops make everything blurry so she can't
  drive home, solved by waiting an hour in the cafe until it wears off. Someone on a tiny phone
  keyboard says it with dropped letters; a rambling man has lost his glasses, a near miss.
sessions:
  - speaker: Noa
    day: 1
    turns:
      - say: "Ugh, seriously? Tonight of all nights."
        expect: {act: ask_bothered}
      - say: "Yes, obviously."
        expect: {act: ask_problem}
      - say: "The drops from the eye test made everything blurry."
        expect: {act: ask_why}
      - say: "I can't drive home like this."
        expect: {act: ask_solvable}
      - say: "Yes, sure."
        expect: {act: ask_solution}
      - say: "Wait in the cafe for an hour until it wears off."
        expect: {act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: "sinc the optician put drops in my eyes i cant focus on anythin, its all fuzzy"
        expect: {act: suggest, matches: "caf[eé]"}
      - say: "thx so much"
        expect: {act: welcome}
  - speaker: Clive
    day: 3
    turns:
      - say: "Right, so, funny story, I was halfway round the shops with the wife's list and, well, I've gone and lost my glasses somewhere, so everything's a blur."
        expect: {not_act: suggest, not_matches: "caf[eé]"}
expect_knowledge:
  - {problem: "the eye test drops made everything blurry", cause: "can't drive home", solution: "wait in the cafe until it wears off"}
