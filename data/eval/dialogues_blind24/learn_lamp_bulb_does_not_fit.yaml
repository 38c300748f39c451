# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Gareth (dictating by voice) teaches an adapter for a bulb that will not fit the lamp; Ji-woo (Korean) benefits"
description: >-
  Lighting showroom. The teacher dictates: no punctuation, missing apostrophes. Day 2 a Korean learner: the bulb is not going in, the size is wrong. Day 3 is a different "does not fit": the lamp box in the car boot.
sessions:
  - speaker: "Gareth"
    day: 1
    turns:
      - say: "oh for goodness sake this is doing my head in"
        expect: {act: "ask_bothered"}
      - say: "yeah it is to be honest"
        expect: {act: "ask_problem"}
      - say: "the bulb I bought wont fit my lamp"
        expect: {act: "ask_why"}
      - say: "I wont be able to switch the lamp on"
        expect: {act: "ask_solvable"}
      - say: "yeah I guess so"
        expect: {act: "ask_solution"}
      - say: "by buying an adapter for the fitting"
        expect: {act: "learned"}
  - speaker: "Ji-woo"
    day: 2
    turns:
      - say: "This light bulb is not going in my lamp, the size is wrong."
        expect: {act: "suggest", matches: "adapt"}
      - say: "Thank you very much, it is very helpful."
        expect: {act: "welcome"}
  - speaker: "Karim"
    day: 3
    turns:
      - say: "The lamp I bought doesn't fit in my car boot, habibi, the box is too big."
        expect: {not_act: "suggest", not_matches: "adapt"}
expect_knowledge:
  - {problem: "bulb won't fit my lamp", cause: "won't be able to switch the lamp on", solution: "buy an adapter for the fitting"}
