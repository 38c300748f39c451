# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Colin's swallowed coin, answered with a question back, is not learned"
description: "Vending machine corridor. A man slightly tipsy after the office party answers How? with a question back; nothing may be learned, and a Maltese speaker with the same trouble gets no suggestion of it."
sessions:
  - speaker: "Colin"
    day: 1
    turns:
      - say: "Ohhh dear. Hic. Not my night, this."
        expect: {act: "ask_bothered"}
      - say: "Yesh... yes, there is."
        expect: {act: "ask_problem"}
      - say: "The vending machine swallowed my pound and gave me nothing."
        expect: {act: "ask_why"}
      - say: "I won't have any water for the train home."
        expect: {act: "ask_solvable"}
      - say: "Yeah, go on."
        expect: {act: "ask_solution"}
      - say: "Why are you asking me, aren't you the clever robot?"
        expect: {not_act: "learned"}
  - speaker: "Marija"
    day: 2
    turns:
      - say: "That snack machine took my coins and nothing came out, ajma."
        expect: {not_act: "suggest", not_matches: "clever robot|asking me"}
expect_no_knowledge:
  - {problem: "The vending machine swallowed my pound and gave me nothing", solution: "Why are you asking me, aren't you the clever robot"}
  - {solution: "Why are you asking me, aren't you the clever robot"}
  - {solution: "why are you asking me, aren't you the clever robot"}
