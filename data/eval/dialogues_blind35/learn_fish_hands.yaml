# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a fishmonger, Christmas Day evening, the mall open late.
# Teacher: Del (Cockney). Day 2: Ploy (Thai learner). Day 3: Chinedu (Nigerian Pidgin).
name: "blind35 fishmonger: Del teaches what to do when your hands stink of fish, Ploy benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (the fish itself has gone off)."
sessions:
  - speaker: "Del"
    day: 1
    turns:
      - say: "Cor, leave it out. Every Christmas, same old."
        expect: {act: "ask_bothered"}
      - say: "Too right there is, mate."
        expect: {act: "ask_problem"}
      - say: "Me hands stink of fish."
        expect: {act: "ask_why"}
      - say: "Nobody's gonna wanna sit next to me at Christmas dinner."
        expect: {act: "ask_solvable"}
      - say: "Yeah, course it is."
        expect: {act: "ask_solution"}
      - say: "Rub 'em with half a lemon, sorted."
        expect: {act: "learned"}
  - speaker: "Ploy"
    day: 2
    turns:
      - say: "My fingers smell so fishy na, I touched all the prawns"
        expect: {act: "suggest", matches: "lemon"}
      - say: "Khop khun ka, thank you"
        expect: {act: "welcome"}
  - speaker: "Chinedu"
    day: 3
    turns:
      - say: "Abeg, dis fish wey I buy don spoil, e dey smell bad well well"
        expect: {not_act: "suggest", not_matches: "lemon"}
expect_knowledge:
  - {problem: "hands stink of fish", cause: "nobody wants to sit next to me at Christmas dinner", solution: "rub them with half a lemon"}
