name: "Terry answers 'How?' with a remark about the darts; nothing is learned and Amira gets no suggestion"
description: >
  Blind suite (written 24 December 2026). Bus station. The answer to "How?" has nothing to do
  with the cancelled bus.
sessions:
  - speaker: Terry
    day: 1
    turns:
      - say: "Ugh, so annoying."
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "My bus has been cancelled."
        expect: {act: ask_why}
      - say: "I'll be late for my shift."
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "Did you see the darts last night? Unbelievable."
        expect: {not_act: learned}
  - speaker: Amira
    day: 2
    turns:
      - say: "they've cancelled the number 9 and I've got to be at work for two"
        expect: {not_act: suggest, not_matches: "darts"}
