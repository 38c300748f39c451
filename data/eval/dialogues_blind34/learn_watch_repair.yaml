# Suite blind34 / learn_watch_repair
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 key and watch kiosk: Agnieszka teaches a new battery for a stopped watch, Winston benefits, Ahmed's strap is broken"
description: "Setting: the key and watch repair kiosk. Teacher: a Polish speaker. Day 2: a Jamaican grandad. Day 3: an Urdu speaker with a different problem (a broken strap)."
sessions:
  - speaker: "Agnieszka"
    day: 1
    turns:
      - say: "Oh no, no, no. Today is not my lucky day."
        expect: {act: "ask_bothered"}
      - say: "Yes, something is."
        expect: {act: "ask_problem"}
      - say: "My watch has stopped."
        expect: {act: "ask_why"}
      - say: "I will not know when is my last bus."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Get a new battery put in at the kiosk."
        expect: {act: "learned"}
  - speaker: "Winston"
    day: 2
    turns:
      - say: "Mi wristwatch nah tick no more"
        expect: {act: "suggest", matches: "battery"}
      - say: "Bless up, tank yuh."
        expect: {act: "welcome"}
  - speaker: "Ahmed"
    day: 3
    turns:
      - say: "The strap of my watch is broken, it fell on the floor"
        expect: {not_act: "suggest", not_matches: "battery"}
expect_knowledge:
  - {problem: "watch has stopped", cause: "not know when the last bus is", solution: "get a new battery put in"}
