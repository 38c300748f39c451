# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Emre teaches that a leaking snow globe is sealed with waterproof glue; Linh benefits"
description: >
  Snow globe workshop. Day 1 Emre, a Turkish learner of English, teaches: his snow globe is leaking
  from the bottom; all the water will run out before Christmas; seal the base with waterproof glue.
  Day 2 Linh, a Vietnamese learner, says water is coming out under her globe and must be told about the glue.
  Day 3 Shaz (Bristolian) had the same leak but it was already fixed: no suggestion.
sessions:
  - speaker: "Emre"
    day: 1
    turns:
      - say: "Ugh, I am so fed up with this."
        expect: {act: "ask_bothered"}
      - say: "Yes, a little."
        expect: {act: "ask_problem"}
      - say: "My snow globe is leaking from the bottom."
        expect: {act: "ask_why"}
      - say: "All the water will run out before Christmas."
        expect: {act: "ask_solvable"}
      - say: "Of course."
        expect: {act: "ask_solution"}
      - say: "Seal the base with the waterproof glue."
        expect: {act: "learned"}
  - speaker: "Linh"
    day: 2
    turns:
      - say: "Water is coming out under my snow globe, it drip on the table."
        expect: {act: "suggest", matches: "glue"}
      - say: "Thank you very much!"
        expect: {act: "welcome"}
  - speaker: "Shaz"
    day: 3
    turns:
      - say: "Mine was leaking earlier but the lady sealed it up for I, it's right as rain now."
        expect: {not_act: "suggest", not_matches: "glue"}
expect_knowledge:
  - {problem: "snow globe leaking", cause: "water will run out", solution: "seal the base with waterproof glue"}
