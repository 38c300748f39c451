# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Lupita (Mexican) teaches a napkin round a crepe leaking chocolate; Sal (New Yorker) benefits"
description: >-
  Crepe van. Day 2: "the Nutella's pourin' out the bottom". Day 3 is a near miss about the same sauce: the van has run out of chocolate sauce.
sessions:
  - speaker: "Lupita"
    day: 1
    turns:
      - say: "Ay, qué lata, this is a disaster."
        expect: {act: "ask_bothered"}
      - say: "Sí, yes, a little."
        expect: {act: "ask_problem"}
      - say: "My crepe is leaking chocolate sauce."
        expect: {act: "ask_why"}
      - say: "I will get chocolate on my clothes."
        expect: {act: "ask_solvable"}
      - say: "Yes, claro."
        expect: {act: "ask_solution"}
      - say: "By asking them to wrap a napkin round the bottom."
        expect: {act: "learned"}
  - speaker: "Sal"
    day: 2
    turns:
      - say: "Oh come on, the Nutella's pourin' out the bottom of this crepe like Niagara Falls."
        expect: {act: "suggest", matches: "napkin"}
      - say: "Thanks, pal, appreciate it."
        expect: {act: "welcome"}
  - speaker: "Breesha"
    day: 3
    turns:
      - say: "The crepe van's after running out of chocolate sauce altogether."
        expect: {not_act: "suggest", not_matches: "napkin"}
expect_knowledge:
  - {problem: "crepe is leaking chocolate sauce", cause: "get chocolate on my clothes", solution: "wrap a napkin round the bottom"}
