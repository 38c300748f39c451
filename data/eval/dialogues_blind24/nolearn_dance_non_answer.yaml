# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Gareth (dictating by voice) answers \"How?\" with a non-answer; nothing is learned, Eleni gets no suggestion"
description: >-
  Dance fitness demo on the main stage. A stitch in the side; the answer to "How?" is "no idea", which is no solution.
sessions:
  - speaker: "Gareth"
    day: 1
    turns:
      - say: "oh man this is not my day"
        expect: {act: "ask_bothered"}
      - say: "yeah it is a bit"
        expect: {act: "ask_problem"}
      - say: "ive got a stitch in my side"
        expect: {act: "ask_why"}
      - say: "I cant keep up with the routine"
        expect: {act: "ask_solvable"}
      - say: "I suppose so yeah"
        expect: {act: "ask_solution"}
      - say: "no idea mate havent got a clue"
        expect: {not_act: "learned"}
  - speaker: "Eleni"
    day: 2
    turns:
      - say: "I have a stitch in my side from the dancing, it is hurting."
        expect: {not_act: "suggest", not_matches: "no idea|clue"}
expect_no_knowledge:
  - {problem: "stitch in my side", solution: "no idea"}
