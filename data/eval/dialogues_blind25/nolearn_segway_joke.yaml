# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Lucía answers with a joke; nothing is learned, Marko gets no suggestion"
description: >-
  Setting: segway tour, Christmas Eve. Day 1: Lucía (Argentinian speaker) complains and states the
  problem 'can't keep my balance on the segway' with a cause, says it can be solved, and then answers 'How?' with a
  joke ('Just grow a third leg, jajaja.'), which must not be learned. Day 2: Marko (Croatian speaker) has the
  same problem and must get no suggestion, and the bad answer must not be repeated.
sessions:
  - speaker: "Lucía"
    day: 1
    turns:
      - say: "Uf, this is terrible."
        expect: {act: ask_bothered}
      - say: "Yes, a lot."
        expect: {act: ask_problem}
      - say: "I can't keep my balance on this segway."
        expect: {act: ask_why}
      - say: "I will fall and hurt myself."
        expect: {act: ask_solvable}
      - say: "Yes, I think."
        expect: {act: ask_solution}
      - say: "Just grow a third leg, jajaja."
        expect: {not_act: learned, not_matches: "good to know"}
  - speaker: "Marko"
    day: 2
    turns:
      - say: "I keep wobbling on the segway, I cannot stay straight."
        expect: {not_act: suggest, not_matches: "third leg"}
expect_no_knowledge:
  - {problem: "can't keep my balance on the segway", solution: "grow a third leg"}
