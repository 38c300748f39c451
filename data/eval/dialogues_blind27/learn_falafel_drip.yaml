# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Rami learns about a dripping falafel wrap, Noa benefits, Hetal's sold-out tahini is different"
description: >
  Falafel stand. A Lebanese speaker teaches that a wrap dripping sauce gets tahini on your coat,
  solved by asking for a paper tray. An Israeli speaker says the sauce leaks out of the bottom; a
  Gujarati speaker finds the stand has run out of tahini, a different trouble.
sessions:
  - speaker: Rami
    day: 1
    turns:
      - say: "Yalla, every time, every single time the same thing."
        expect: {act: ask_bothered}
      - say: "Yes, habibi, yes."
        expect: {act: ask_problem}
      - say: "My falafel wrap is dripping sauce everywhere."
        expect: {act: ask_why}
      - say: "I will get tahini all over my good coat."
        expect: {act: ask_solvable}
      - say: "Sure, of course."
        expect: {act: ask_solution}
      - say: "Ask them to put the wrap in a paper tray."
        expect: {act: learned}
  - speaker: Noa
    day: 2
    turns:
      - say: "The sauce keeps leaking out the bottom of my wrap, it's a total mess."
        expect: {act: suggest, matches: "tray"}
      - say: "Toda, thanks!"
        expect: {act: welcome}
  - speaker: Hetal
    day: 3
    turns:
      - say: "The falafel stand has finished all the tahini sauce, they are saying no more tonight."
        expect: {not_act: suggest, not_matches: "tray"}
expect_knowledge:
  - {problem: "falafel wrap is dripping sauce", cause: "get tahini on my coat", solution: "put the wrap in a paper tray"}
