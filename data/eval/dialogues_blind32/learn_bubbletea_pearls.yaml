# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Nino teaches about pearls clogging the straw, Thiri benefits"
description: "Bubble tea shop. A Georgian learner teaches; a Burmese learner says the black balls block the straw; a Hawaiian surfer finds the shop has run out of pearls (a different trouble)."
sessions:
  - speaker: "Nino"
    day: 1
    turns:
      - say: "Oh, this evening is not so good for me."
        expect: {act: "ask_bothered"}
      - say: "Yes, there is something."
        expect: {act: "ask_problem"}
      - say: "The tapioca pearls get stuck in my straw."
        expect: {act: "ask_why"}
      - say: "I cannot drink my tea."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think."
        expect: {act: "ask_solution"}
      - say: "You could ask for a wide straw."
        expect: {act: "learned"}
  - speaker: "Thiri"
    day: 2
    turns:
      - say: "Excuse me, the black balls keep blocking inside the straw, nothing coming up."
        expect: {act: "suggest", matches: "wide"}
      - say: "Thank you so much, ah."
        expect: {act: "welcome"}
  - speaker: "Kawika"
    day: 3
    turns:
      - say: "Ho, dey wen run out of tapioca pearls, brah, no mo boba tonight."
        expect: {not_act: "suggest", not_matches: "wide"}
expect_knowledge:
  - {problem: "tapioca pearls stuck in my straw", cause: "cannot drink my tea", solution: "ask for a wide straw"}
