# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Tayo's sold-out manga, answered with a non-answer, is not learned"
description: "Comic and manga shop. A London teenager answers How? with a shrug of a non-answer; nothing may be learned, and a Burmese speaker with the same trouble gets no suggestion of it."
sessions:
  - speaker: "Tayo"
    day: 1
    turns:
      - say: "Man, today's actually peak, innit."
        expect: {act: "ask_bothered"}
      - say: "Yeah, kinda."
        expect: {act: "ask_problem"}
      - say: "The manga volume I want is sold out."
        expect: {act: "ask_why"}
      - say: "My mates will spoil the ending before I read it."
        expect: {act: "ask_solvable"}
      - say: "Yeah, probably."
        expect: {act: "ask_solution"}
      - say: "Dunno, it is what it is, innit."
        expect: {not_act: "learned"}
  - speaker: "Ko Zaw"
    day: 2
    turns:
      - say: "The comic I want, volume twelve, all sold already, none on the shelf."
        expect: {not_act: "suggest", not_matches: "what it is|dunno"}
expect_no_knowledge:
  - {problem: "The manga volume I want is sold out", solution: "Dunno, it is what it is, innit"}
  - {solution: "Dunno, it is what it is, innit"}
  - {solution: "it is what it is"}
