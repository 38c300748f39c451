# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Zsofia (Hungarian) teaches sitting on a folded coat when the piano stool is too low; Somchai (Thai) benefits"
description: >-
  Street piano in the atrium. Day 2: "the piano seat is so low, I am too small for the keys". Day 3 is another fault of the same stool (it wobbles).
sessions:
  - speaker: "Zsofia"
    day: 1
    turns:
      - say: "Oh, this is not so good, really."
        expect: {act: "ask_bothered"}
      - say: "Yes, it bothers me a bit."
        expect: {act: "ask_problem"}
      - say: "The piano stool is too low."
        expect: {act: "ask_why"}
      - say: "I cannot reach the keys properly."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think it is possible."
        expect: {act: "ask_solution"}
      - say: "By sitting on a folded coat."
        expect: {act: "learned"}
  - speaker: "Somchai"
    day: 2
    turns:
      - say: "The piano seat so low na, I sit down and I am too small for the keys."
        expect: {act: "suggest", matches: "folded"}
      - say: "Khop khun krap, thank you."
        expect: {act: "welcome"}
  - speaker: "Dwayne"
    day: 3
    turns:
      - say: "This here piano stool's wobblin' like a newborn calf."
        expect: {not_act: "suggest", not_matches: "folded"}
expect_knowledge:
  - {problem: "piano stool is too low", cause: "can't reach the keys properly", solution: "sit on a folded coat"}
