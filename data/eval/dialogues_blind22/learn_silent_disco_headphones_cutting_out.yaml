# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Jaden (teen, text speak) teaches swapping headphones that cut out; Lucia benefits"
description: "Setting: silent disco in the atrium. Day 1 Jaden (teen) teaches the problem, its cause and a solution; day 2 Lucia (Spanish) says the same problem in other words and must be offered the solution; day 3 Sophie (mum with a newborn) says something alike (near miss: headphones too loud, not cutting out) and must not be offered it."
sessions:
  - speaker: "Jaden"
    day: 1
    turns:
      - say: "ugh this is so annoying ngl"
        expect: {act: ask_bothered}
      - say: "yeah deffo"
        expect: {act: ask_problem}
      - say: "my headphones keep cuttin out every 2 mins"
        expect: {act: ask_why}
      - say: "i miss half the song n look like an idiot dancin to nothin"
        expect: {act: ask_solvable}
      - say: "yeah probs"
        expect: {act: ask_solution}
      - say: "swap them at the desk by the DJ they got loads of spare ones"
        expect: {act: learned}
  - speaker: "Lucia"
    day: 2
    turns:
      - say: "The music in my headphones is stopping all the time, it goes silent and then comes back."
        expect: {act: suggest, matches: "swap"}
      - say: "Ay, gracias, thank you!"
        expect: {act: welcome}
  - speaker: "Sophie"
    day: 3
    turns:
      - say: "These headphones are far too loud, they're hurting my ears."
        expect: {not_act: suggest, not_matches: "swap"}
expect_knowledge:
  - {problem: "headphones keep cutting out", cause: "miss half the song", solution: "swap them at the desk by the DJ"}
