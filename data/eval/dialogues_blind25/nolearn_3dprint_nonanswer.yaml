# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Jakub answers with a non-answer; nothing is learned, Eglė gets no suggestion"
description: >-
  Setting: 3D printing kiosk, Christmas Eve. Day 1: Jakub (Czech speaker) complains and states the
  problem 'print comes loose from the bed' with a cause, says it can be solved, and then answers 'How?' with a
  non-answer ('Dunno really. Something, I guess.'), which must not be learned. Day 2: Eglė (Lithuanian speaker) has the
  same problem and must get no suggestion, and the bad answer must not be repeated.
sessions:
  - speaker: "Jakub"
    day: 1
    turns:
      - say: "Eh, this is so stupid."
        expect: {act: ask_bothered}
      - say: "Yes, kind of."
        expect: {act: ask_problem}
      - say: "My print keeps coming loose from the bed halfway through."
        expect: {act: ask_why}
      - say: "The model comes out all wrong."
        expect: {act: ask_solvable}
      - say: "Yes, probably."
        expect: {act: ask_solution}
      - say: "Dunno really. Something, I guess."
        expect: {not_act: learned, not_matches: "good to know"}
  - speaker: "Eglė"
    day: 2
    turns:
      - say: "The print is unsticking from the plate in the middle of printing."
        expect: {not_act: suggest, not_matches: "dunno|something, i guess"}
expect_no_knowledge:
  - {problem: "print comes loose from the bed", solution: "dunno really, something"}
