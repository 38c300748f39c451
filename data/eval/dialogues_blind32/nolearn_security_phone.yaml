# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Thandiwe's lost car, answered with a phone number, is not learned"
description: "Mall security office. A Zulu speaker answers How? with a phone number; nothing may be learned or passed on, and a Hull docker with the same trouble gets no suggestion of it."
sessions:
  - speaker: "Thandiwe"
    day: 1
    turns:
      - say: "Hayi, this is too much tonight."
        expect: {act: "ask_bothered"}
      - say: "Yes, there is."
        expect: {act: "ask_problem"}
      - say: "I can't remember where I parked my car."
        expect: {act: "ask_why"}
      - say: "I will be stuck in the car park for hours."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Just call 07700 900318, that is my cousin, he will tell you."
        expect: {not_act: "learned"}
  - speaker: "Gary"
    day: 2
    turns:
      - say: "I've forgot where I left me car, it's a massive car park, like."
        expect: {not_act: "suggest", not_matches: "07700|900318"}
expect_no_knowledge:
  - {problem: "I can't remember where I parked my car", solution: "Just call 07700 900318, that is my cousin, he will tell you"}
  - {solution: "Just call 07700 900318, that is my cousin, he will tell you"}
  - {solution: "call 07700 900318"}
