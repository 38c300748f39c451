# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Crêpe stall: a joke answer (asbestos hands) must not be learned"
description: >
  Setting: crêpe stall. Day 1 Dmytro (Ukrainian) complains the crêpe is too hot to hold and he will burn his
  fingers, then jokes 'grow asbestos hands'. Day 2 Sharon (Black Country) cannot hold her red-hot pancake and
  must get no suggestion.
sessions:
  - speaker: "Dmytro"
    day: 1
    turns:
      - say: "Ох, this is so annoying."
        expect: {act: "ask_bothered"}
      - say: "Yes, very much."
        expect: {act: "ask_problem"}
      - say: "The crêpe is too hot to hold."
        expect: {act: "ask_why"}
      - say: "I will burn my fingers."
        expect: {act: "ask_solvable"}
      - say: "Yes, sure."
        expect: {act: "ask_solution"}
      - say: "Just grow asbestos hands, ha ha."
        expect: {not_act: "learned"}
  - speaker: "Sharon"
    day: 2
    turns:
      - say: "This pancake's red hot, I cor hold it."
        expect: {not_act: "suggest", not_matches: "asbestos"}
expect_no_knowledge:
  - {problem: "crêpe too hot to hold", solution: "grow asbestos hands"}
