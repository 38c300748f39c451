# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Dorothy (polite elderly lady) teaches winding tangled wool into a ball; Arthur (Yorkshire farmer) benefits"
description: >-
  Yarn and knitting shop. Day 2 in Yorkshire dialect (yarn, all gone in knots, bird's nest). Day 3 is a knot of another kind (a knot in the shoulder from knitting).
sessions:
  - speaker: "Dorothy"
    day: 1
    turns:
      - say: "Oh dear, I'm so sorry, this is all rather trying."
        expect: {act: "ask_bothered"}
      - say: "Well, yes, I'm afraid it is, if you don't mind me saying."
        expect: {act: "ask_problem"}
      - say: "My wool keeps getting tangled."
        expect: {act: "ask_why"}
      - say: "I can't knit with it, I'm sorry to say."
        expect: {act: "ask_solvable"}
      - say: "Oh yes, I should think so."
        expect: {act: "ask_solution"}
      - say: "By winding it into a ball before you start."
        expect: {act: "learned"}
  - speaker: "Arthur"
    day: 2
    turns:
      - say: "This yarn's all gone in knots, it's like a bird's nest, I can't do owt wi' it."
        expect: {act: "suggest", matches: "into a ball"}
      - say: "Champion, ta very much."
        expect: {act: "welcome"}
  - speaker: "Zsofia"
    day: 3
    turns:
      - say: "I have a big knot in my shoulder from knitting the whole day."
        expect: {not_act: "suggest", not_matches: "into a ball"}
expect_knowledge:
  - {problem: "wool keeps getting tangled", cause: "can't knit with it", solution: "wind it into a ball"}
