# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a sports physio stand, Christmas Day evening, the mall open late.
# Teacher: Pieter (South African). Day 2: Emre (Turkish learner). Day 3: Dougie (Aberdonian, Doric).
name: "blind35 sports physio: Pieter teaches what to do about a sore knee, Emre benefits"
description: "Learning suite. Day 3 is the same trouble already over (the knee was sore this morning, fine now)."
sessions:
  - speaker: "Pieter"
    day: 1
    turns:
      - say: "Eish, man. Ag, this is not lekker."
        expect: {act: "ask_bothered"}
      - say: "Ja, for sure."
        expect: {act: "ask_problem"}
      - say: "My knee is sore from training."
        expect: {act: "ask_why"}
      - say: "I won't be able to run the Boxing Day parkrun tomorrow."
        expect: {act: "ask_solvable"}
      - say: "Ja, I think so."
        expect: {act: "ask_solution"}
      - say: "Hold an ice pack on it for twenty minutes."
        expect: {act: "learned"}
  - speaker: "Emre"
    day: 2
    turns:
      - say: "My knee is very pain after the football, I cannot bend it"
        expect: {act: "suggest", matches: "ice pack"}
      - say: "Tesekkurler, thank you."
        expect: {act: "welcome"}
  - speaker: "Dougie"
    day: 3
    turns:
      - say: "Ma knee wis sair this mornin but it's fine noo"
        expect: {not_act: "suggest", not_matches: "ice pack"}
expect_knowledge:
  - {problem: "knee is sore", cause: "can't run the parkrun", solution: "hold an ice pack on it"}
