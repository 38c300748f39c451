# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Priya (pregnant, shopping with her partner) teaches hemming tape for curtains too long; Joost (Dutch) benefits"
description: >-
  Curtain and blinds shop. Day 2 a Dutch learner says the curtains are much too long and lie on the ground. Day 3 is a different "too long": the queue in the curtain shop.
sessions:
  - speaker: "Priya"
    day: 1
    turns:
      - say: "Honestly, today of all days, this is the last thing I need."
        expect: {act: "ask_bothered"}
      - say: "Yeah, kind of, yeah."
        expect: {act: "ask_problem"}
      - say: "The curtains we bought are too long for the window."
        expect: {act: "ask_why"}
      - say: "They'll drag on the floor."
        expect: {act: "ask_solvable"}
      - say: "I think so, yeah."
        expect: {act: "ask_solution"}
      - say: "By taking them up with iron-on hemming tape."
        expect: {act: "learned"}
  - speaker: "Joost"
    day: 2
    turns:
      - say: "I have bought curtains but they are much too long, a big piece lies on the ground."
        expect: {act: "suggest", matches: "hemming"}
      - say: "Ah, super, thanks!"
        expect: {act: "welcome"}
  - speaker: "Jade"
    day: 3
    turns:
      - say: "the queue in the curtain shop is way too long ive been stood here forever"
        expect: {not_act: "suggest", not_matches: "hemming"}
expect_knowledge:
  - {problem: "curtains are too long for the window", cause: "drag on the floor", solution: "take them up with iron-on hemming tape"}
