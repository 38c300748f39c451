# Suite blind34 / learn_climbing_wall
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 climbing wall: Kev teaches chalk for sweaty hands, Aroha benefits, Tomasz has finished"
description: "Setting: the indoor climbing wall. Teacher: a Scouser. Day 2: a New Zealander. Day 3: a Polish speaker whose sweaty hands are over."
sessions:
  - speaker: "Kev"
    day: 1
    turns:
      - say: "Ah, for God's sake, la."
        expect: {act: "ask_bothered"}
      - say: "Yeah, there is, like."
        expect: {act: "ask_problem"}
      - say: "Me hands are sweaty."
        expect: {act: "ask_why"}
      - say: "I keep slippin' off the holds."
        expect: {act: "ask_solvable"}
      - say: "Yeah, defo."
        expect: {act: "ask_solution"}
      - say: "Put chalk on your hands."
        expect: {act: "learned"}
  - speaker: "Aroha"
    day: 2
    turns:
      - say: "My palms are all clammy, eh, I can't grip anything on this wall"
        expect: {act: "suggest", matches: "chalk"}
      - say: "Sweet as, thanks."
        expect: {act: "welcome"}
  - speaker: "Tomasz"
    day: 3
    turns:
      - say: "Before my hands were sweating, but now it is fine, I already finished the climb."
        expect: {not_act: "suggest", not_matches: "chalk"}
expect_knowledge:
  - {problem: "sweaty hands", cause: "slip off the holds", solution: "put chalk on your hands"}
