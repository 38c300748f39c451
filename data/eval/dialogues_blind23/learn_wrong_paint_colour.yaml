# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Siobhan teaches that wrongly mixed paint goes back with the colour card; Dave benefits"
description: >
  Paint-mixing counter. Day 1 Siobhan (Northern Irish) teaches: the paint they mixed is the wrong
  colour; the kitchen'll look like a swimming pool; take the tin back with the colour card and get it remixed.
  Day 2 Dave (Bristolian) says the emulsion doesn't match the swatch and must be told to get it remixed.
  Day 3 Jayden's paint is the right colour but the lid is stuck: no remix suggestion.
sessions:
  - speaker: "Siobhan"
    day: 1
    turns:
      - say: "Ach, would you look at this. Typical."
        expect: {act: "ask_bothered"}
      - say: "Aye, it is."
        expect: {act: "ask_problem"}
      - say: "The paint they mixed is the wrong colour."
        expect: {act: "ask_why"}
      - say: "The kitchen'll look like a swimming pool."
        expect: {act: "ask_solvable"}
      - say: "Aye, surely."
        expect: {act: "ask_solution"}
      - say: "Take the tin back with the colour card and get it remixed."
        expect: {act: "learned"}
  - speaker: "Dave"
    day: 2
    turns:
      - say: "This emulsion they done me don't match the swatch, it's miles out."
        expect: {act: "suggest", matches: "remix"}
      - say: "Cheers drive, ta."
        expect: {act: "welcome"}
  - speaker: "Jayden"
    day: 3
    turns:
      - say: "paints the right colour but the lids stuck on and i cant get it open"
        expect: {not_act: "suggest", not_matches: "remix"}
expect_knowledge:
  - {problem: "paint wrong colour", cause: "kitchen will look like a swimming pool", solution: "take the tin back and get it remixed"}
