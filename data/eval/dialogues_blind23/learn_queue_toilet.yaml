# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Kev teaches that needing the loo in the midnight queue means getting your spot saved; Jayden benefits"
description: >
  Queue for a console launch at midnight. Day 1 Kev (Bristolian) teaches: he needs the toilet; he'll lose
  his place in the queue; get the person behind you to save your spot.
  Day 2 Jayden, a teenager with a broken arm, is bursting for a wee in the line and must be told about the
  person behind. Day 3 Gaz has been to the loo already and lost his place: a different trouble.
sessions:
  - speaker: "Kev"
    day: 1
    turns:
      - say: "Gert annoying, this is."
        expect: {act: "ask_bothered"}
      - say: "Yeah, a bit."
        expect: {act: "ask_problem"}
      - say: "I need the toilet."
        expect: {act: "ask_why"}
      - say: "I'll lose my place in the queue."
        expect: {act: "ask_solvable"}
      - say: "Yeah, course."
        expect: {act: "ask_solution"}
      - say: "Get the person behind you to save your spot."
        expect: {act: "learned"}
  - speaker: "Jayden"
    day: 2
    turns:
      - say: "bursting for a wee rn but im not leaving this line"
        expect: {act: "suggest", matches: "behind you|save your spot"}
      - say: "thanks bro"
        expect: {act: "welcome"}
  - speaker: "Gaz"
    day: 3
    turns:
      - say: "Went to the loo and some lad's only gone and nicked my place in the queue."
        expect: {not_act: "suggest", not_matches: "behind you|save your spot"}
expect_knowledge:
  - {problem: "need the toilet", cause: "lose my place in the queue", solution: "get the person behind you to save your spot"}
