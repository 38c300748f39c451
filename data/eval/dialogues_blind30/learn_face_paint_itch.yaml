# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A primary school teacher teaches moisturiser under face paint; a Thai learner benefits"
description: "Setting: magic and joke shop. Day 1 Miss Okafor (primary school teacher) teaches, in the pattern of the background's first conversation: problem 'face paint makes my skin itch', cause 'come out in a rash', solution 'put moisturiser on first'. Day 2 Ploy (Thai learner) states the same problem in other words and must get the suggestion. Day 3 Jordan (dad) has a near miss (dried-up face paint, not itchy skin) and must not get it."
sessions:
  - speaker: "Miss Okafor"
    day: 1
    turns:
      - say: "Honestly, what a day it's been."
        expect: {act: ask_bothered}
      - say: "Yes, actually, there is."
        expect: {act: ask_problem}
      - say: "This face paint makes my skin itch like mad."
        expect: {act: ask_why}
      - say: "I'll come out in a rash before the party's even started."
        expect: {act: ask_solvable}
      - say: "Yes, definitely."
        expect: {act: ask_solution}
      - say: "Put a thin layer of moisturiser on first and then paint over it."
        expect: {act: learned}
  - speaker: "Ploy"
    day: 2
    turns:
      - say: "This face paint making my face very itchy."
        expect: {act: suggest, matches: "moisturi[sz]er"}
      - say: "Thank you ka."
        expect: {act: welcome}
  - speaker: "Jordan"
    day: 3
    turns:
      - say: "The face paint's all dried up and cracked in the pot."
        expect: {not_act: suggest, not_matches: "moisturi[sz]er"}
expect_knowledge:
  - {problem: "face paint makes my skin itch", cause: "come out in a rash", solution: "put moisturiser on first"}
