# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Kofi answers with a joke about sticky hands; nothing is learned"
description: >
  Waffle stand. Kofi (Ghanaian) complains that his hands are sticky from the syrup and it is getting all
  over his shopping bags, then answers "how?" with a joke. Nothing may be learned, and on day 2 Simran,
  translating for her nani, must get no suggestion for sticky fingers.
sessions:
  - speaker: "Kofi"
    day: 1
    turns:
      - say: "Chale, this is wahala oo."
        expect: {act: "ask_bothered"}
      - say: "Yes oo."
        expect: {act: "ask_problem"}
      - say: "My hands are sticky from the syrup."
        expect: {act: "ask_why"}
      - say: "It is getting all over my shopping bags."
        expect: {act: "ask_solvable"}
      - say: "Yes, maybe."
        expect: {act: "ask_solution"}
      - say: "Just wait for Santa to come and wash them, hehe."
        expect: {not_act: "learned"}
  - speaker: "Simran"
    day: 2
    turns:
      - say: "My fingers are all gluey from the waffle sauce."
        expect: {not_act: "suggest", not_matches: "santa|wash them"}
expect_no_knowledge:
  - {problem: "hands sticky", solution: "wait for Santa to wash them"}
