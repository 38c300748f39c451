# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Trinidadian teaches waterproof mascara; a Lithuanian learner benefits"
description: "Setting: make-up counter. Day 1 Keisha (Trinidadian) teaches, in the pattern of the background's first conversation: problem 'mascara running', cause 'panda eyes in the photos', solution 'use a waterproof one'. Day 2 Rūta (Lithuanian learner) states the same problem in other words and must get the suggestion. Day 3 Priya (shopper) has a near miss (dry mascara, not running mascara) and must not get it."
sessions:
  - speaker: "Keisha"
    day: 1
    turns:
      - say: "Lawd, this is too much for me tonight."
        expect: {act: ask_bothered}
      - say: "Yes, darling, plenty."
        expect: {act: ask_problem}
      - say: "My mascara keeps running down my face."
        expect: {act: ask_why}
      - say: "I'll have panda eyes in all the Christmas photos."
        expect: {act: ask_solvable}
      - say: "Sure, of course."
        expect: {act: ask_solution}
      - say: "Use a waterproof one, girl."
        expect: {act: learned}
  - speaker: "Rūta"
    day: 2
    turns:
      - say: "My eye make-up is all the time smudging down on my cheeks."
        expect: {act: suggest, matches: "waterproof"}
      - say: "Ačiū, thank you so much!"
        expect: {act: welcome}
  - speaker: "Priya"
    day: 3
    turns:
      - say: "My mascara's gone all dry and clumpy in the tube."
        expect: {not_act: suggest, not_matches: "waterproof"}
expect_knowledge:
  - {problem: "mascara running", cause: "panda eyes in the photos", solution: "use a waterproof one"}
