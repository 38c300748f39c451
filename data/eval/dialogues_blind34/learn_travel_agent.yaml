# Suite blind34 / learn_travel_agent
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 travel agent: Selam teaches renewing a passport that expires soon, Ioana benefits, Terry has his new one"
description: "Setting: the travel agent. Teacher: an Amharic speaker. Day 2: a Romanian speaker. Day 3: a mildly sweary customer whose passport trouble is over."
sessions:
  - speaker: "Selam"
    day: 1
    turns:
      - say: "Ah, this is very hard for me today."
        expect: {act: "ask_bothered"}
      - say: "Yes, there is something, yes."
        expect: {act: "ask_problem"}
      - say: "My passport expires soon."
        expect: {act: "ask_why"}
      - say: "They will not let me on the plane."
        expect: {act: "ask_solvable"}
      - say: "Yes, it is possible."
        expect: {act: "ask_solution"}
      - say: "Renew the passport online before you book."
        expect: {act: "learned"}
  - speaker: "Ioana"
    day: 2
    turns:
      - say: "My passport is almost out of date and I want to fly in the spring"
        expect: {act: "suggest", matches: "renew"}
      - say: "Multumesc, thank you!"
        expect: {act: "welcome"}
  - speaker: "Terry"
    day: 3
    turns:
      - say: "Got me new passport through last month, took bloody ages, sorted now though"
        expect: {not_act: "suggest", not_matches: "renew"}
expect_knowledge:
  - {problem: "passport expires soon", cause: "not let on the plane", solution: "renew the passport online"}
