# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Kayleigh (Geordie) teaches wet wipes for sticky churros hands; Agnieszka benefits"
description: "Setting: churros cart. Day 1 Kayleigh (Geordie) teaches the problem, its cause and a solution; day 2 Agnieszka (Polish) says the same problem in other words and must be offered the solution; day 3 Jaden (teen) says something alike (near miss: a sticky table, not sticky hands) and must not be offered it."
sessions:
  - speaker: "Kayleigh"
    day: 1
    turns:
      - say: "Eeh, this is doin me heed in, man."
        expect: {act: ask_bothered}
      - say: "Aye, it is, pet."
        expect: {act: ask_problem}
      - say: "Me hands are all sticky from the churros sauce."
        expect: {act: ask_why}
      - say: "I'll get chocolate all ower me new coat, like."
        expect: {act: ask_solvable}
      - say: "Aye, easy."
        expect: {act: ask_solution}
      - say: "Just grab a few wet wipes from the churros cart, they keep a box."
        expect: {act: learned}
  - speaker: "Agnieszka"
    day: 2
    turns:
      - say: "My fingers are all gooey with chocolate and sugar, is not nice."
        expect: {act: suggest, matches: "wet ?wipe"}
      - say: "Oh, thank you, very kind."
        expect: {act: welcome}
  - speaker: "Jaden"
    day: 3
    turns:
      - say: "the table by the churros cart is all sticky ew"
        expect: {not_act: suggest, not_matches: "wet ?wipe"}
expect_knowledge:
  - {problem: "sticky hands", cause: "get chocolate on my coat", solution: "grab wet wipes from the churros cart"}
