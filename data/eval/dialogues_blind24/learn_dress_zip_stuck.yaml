# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Jade (stroppy teenager) teaches rubbing a pencil on a stuck zip; Lupita (Mexican) benefits"
description: >-
  Prom and party dress shop. Day 2: "the zipper of this dress will not move, it's jammed". Day 3 is a broken zip (the pull tab snapped off), which a pencil cannot fix.
sessions:
  - speaker: "Jade"
    day: 1
    turns:
      - say: "ugh this is literally the worst"
        expect: {act: "ask_bothered"}
      - say: "yeah obviously"
        expect: {act: "ask_problem"}
      - say: "the zip on this dress is stuck"
        expect: {act: "ask_why"}
      - say: "i cant get the dress off"
        expect: {act: "ask_solvable"}
      - say: "yeah i guess"
        expect: {act: "ask_solution"}
      - say: "rub a pencil along the teeth"
        expect: {act: "learned"}
  - speaker: "Lupita"
    day: 2
    turns:
      - say: "Ay, the zipper of this dress will not move, it's jammed."
        expect: {act: "suggest", matches: "pencil"}
      - say: "Gracias, thank you so much!"
        expect: {act: "welcome"}
  - speaker: "Priya"
    day: 3
    turns:
      - say: "The little pull tab's snapped clean off the zip on my dress."
        expect: {not_act: "suggest", not_matches: "pencil"}
expect_knowledge:
  - {problem: "zip on the dress is stuck", cause: "can't get the dress off", solution: "rub a pencil along the teeth"}
