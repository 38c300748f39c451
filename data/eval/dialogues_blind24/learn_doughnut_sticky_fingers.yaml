# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Alfie (eight, typing) teaches a wet wipe for sticky fingers; Arthur (Yorkshire farmer) benefits"
description: >-
  Doughnut stand. Day 2: "Me hands are all claggy wi' jam". Day 3 is the same trouble already over (hands washed).
sessions:
  - speaker: "Alfie"
    day: 1
    turns:
      - say: "this is so yucky"
        expect: {act: "ask_bothered"}
      - say: "yeah"
        expect: {act: "ask_problem"}
      - say: "my fingers are all sticky from the donut"
        expect: {act: "ask_why"}
      - say: "i will get jam on my coat and mum will be cross"
        expect: {act: "ask_solvable"}
      - say: "yes i think so"
        expect: {act: "ask_solution"}
      - say: "wipe them with a wet wipe"
        expect: {act: "learned"}
  - speaker: "Arthur"
    day: 2
    turns:
      - say: "Me hands are all claggy wi' jam off this doughnut."
        expect: {act: "suggest", matches: "wipe"}
      - say: "Grand, cheers."
        expect: {act: "welcome"}
  - speaker: "Somchai"
    day: 3
    turns:
      - say: "Before my hand sticky from doughnut, but I wash already, now clean, no problem."
        expect: {not_act: "suggest", not_matches: "wipe"}
expect_knowledge:
  - {problem: "fingers are sticky", cause: "get jam on my coat", solution: "wipe them with a wet wipe"}
