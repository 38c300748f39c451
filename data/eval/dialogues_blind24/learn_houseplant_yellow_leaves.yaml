# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Somchai (Thai) teaches watering less often when leaves go yellow; Karim (Egyptian) benefits"
description: >-
  House-plant stall. Day 2: "the leaves on my fern are all turning yellow". Day 3 is brown crispy leaves (dictated by voice, "of" for "have"), where watering less would be the wrong advice.
sessions:
  - speaker: "Somchai"
    day: 1
    turns:
      - say: "Oh, not happy na, really not happy."
        expect: {act: "ask_bothered"}
      - say: "Yes krap."
        expect: {act: "ask_problem"}
      - say: "My plant leaves are going yellow."
        expect: {act: "ask_why"}
      - say: "It will die."
        expect: {act: "ask_solvable"}
      - say: "Yes, can."
        expect: {act: "ask_solution"}
      - say: "By watering it less often."
        expect: {act: "learned"}
  - speaker: "Karim"
    day: 2
    turns:
      - say: "The leaves on my fern are all turning yellow, wallahi, I don't know what to do."
        expect: {act: "suggest", matches: "less often"}
      - say: "Shukran, thank you my friend."
        expect: {act: "welcome"}
  - speaker: "Gareth"
    day: 3
    turns:
      - say: "the leaves on my plant of gone brown and crispy at the edges"
        expect: {not_act: "suggest", not_matches: "less often"}
expect_knowledge:
  - {problem: "plant leaves are going yellow", cause: "it will die", solution: "water it less often"}
