# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Bernard at the mobility scooter hire teaches about a scooter that won't move; Irene benefits; a beeping card machine is a different problem"
description: >
  Elderly Bernard teaches that a hire scooter that keeps beeping and won't move means he can't get
  round the shops, and that flicking the lever at the back from push to drive solves it. Next day
  Irene says the scooter she hired just beeps and won't budge and must be told about the lever. On
  day 3 Femi's card machine keeps beeping and won't take his card: a different problem.
sessions:
  - speaker: Bernard
    day: 1
    turns:
      - say: "Oh, this blessed contraption."
        expect: {act: ask_bothered}
      - say: "Yes, rather."
        expect: {act: ask_problem}
      - say: "The hire scooter keeps beeping and won't move."
        expect: {act: ask_why}
      - say: "I can't get round the shops."
        expect: {act: ask_solvable}
      - say: "Yes, I found out how."
        expect: {act: ask_solution}
      - say: "Flick the lever at the back from push to drive."
        expect: {act: learned}
  - speaker: Irene
    day: 2
    turns:
      - say: "This scooter I've hired just beeps at me and won't budge."
        expect: {act: suggest, matches: "lever"}
      - say: "Thank you, dear."
        expect: {act: welcome}
  - speaker: Femi
    day: 3
    turns:
      - say: "The card machine keeps beeping and won't take my card."
        expect: {not_act: suggest, not_matches: "lever"}
expect_knowledge:
  - {problem: "hire scooter keeps beeping and won't move", cause: "can't get round the shops", solution: "flick the lever at the back from push to drive"}
