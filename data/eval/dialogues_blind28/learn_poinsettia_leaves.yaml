# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Plant shop: a Portuguese customer teaches about a poinsettia shedding leaves; a Ukrainian learner benefits"
description: >
  Setting: plant shop and florist. Day 1 Joana (Portuguese) teaches: her poinsettia is dropping its leaves -> it
  will be bare before New Year -> keep it somewhere warm, away from draughts. Day 2 Oksana (Ukrainian) says her
  Christmas star plant is losing all its leaves. Day 3 Rob (dad) says his holly wreath is dropping its berries:
  near miss.
sessions:
  - speaker: "Joana"
    day: 1
    turns:
      - say: "Ai, que chatice. So annoying."
        expect: {act: "ask_bothered"}
      - say: "Sim, yes, very."
        expect: {act: "ask_problem"}
      - say: "My poinsettia is dropping its leaves."
        expect: {act: "ask_why"}
      - say: "It will be bare before New Year."
        expect: {act: "ask_solvable"}
      - say: "Yes, of course."
        expect: {act: "ask_solution"}
      - say: "Keep it somewhere warm, away from draughts."
        expect: {act: "learned"}
  - speaker: "Oksana"
    day: 2
    turns:
      - say: "My Christmas star plant is losing all leaves, they fall everywhere on the floor."
        expect: {act: "suggest", matches: "draught"}
      - say: "Дякую, thank you."
        expect: {act: "welcome"}
  - speaker: "Rob"
    day: 3
    turns:
      - say: "The holly wreath we bought is dropping its berries all over the hall."
        expect: {not_act: "suggest", not_matches: "draught"}
expect_knowledge:
  - {problem: "poinsettia dropping leaves", cause: "be bare", solution: "keep it somewhere warm"}
