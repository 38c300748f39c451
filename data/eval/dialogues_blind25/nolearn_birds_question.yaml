# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Erik answers with a question back; nothing is learned, Asha gets no suggestion"
description: >-
  Setting: bird of prey display, Christmas Eve. Day 1: Erik (Swedish speaker) complains and states the
  problem 'son is scared of the eagle' with a cause, says it can be solved, and then answers 'How?' with a
  question back ('What would you do, robot?'), which must not be learned. Day 2: Asha (Nepali speaker) has the
  same problem and must get no suggestion, and the bad answer must not be repeated.
sessions:
  - speaker: "Erik"
    day: 1
    turns:
      - say: "Oj, oj, this is not good."
        expect: {act: ask_bothered}
      - say: "Yes, a little."
        expect: {act: ask_problem}
      - say: "My son is scared of the big eagle."
        expect: {act: ask_why}
      - say: "He is crying and wants to go home."
        expect: {act: ask_solvable}
      - say: "Yes, I hope."
        expect: {act: ask_solution}
      - say: "What would you do, robot?"
        expect: {not_act: learned, not_matches: "good to know"}
  - speaker: "Asha"
    day: 2
    turns:
      - say: "My little girl is frightened of the big hawk."
        expect: {not_act: suggest, not_matches: "what would you do"}
expect_no_knowledge:
  - {problem: "son is scared of the eagle", solution: "what would you do"}
