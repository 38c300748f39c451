# Suite blind34 / learn_ski_wear
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 ski-wear shop: Gaz teaches a half size bigger for pinching boots, Thiago benefits, Siobhan's boots are too loose"
description: "Setting: the ski-wear shop. Teacher: a Geordie. Day 2: a Brazilian Portuguese speaker. Day 3: someone from Belfast with the opposite problem (boots too loose)."
sessions:
  - speaker: "Gaz"
    day: 1
    turns:
      - say: "Eee, man, what a carry on."
        expect: {act: "ask_bothered"}
      - say: "Aye, summat's up."
        expect: {act: "ask_problem"}
      - say: "These ski boots pinch me toes."
        expect: {act: "ask_why"}
      - say: "I'll not last a full day on the slopes."
        expect: {act: "ask_solvable"}
      - say: "Aye, it is."
        expect: {act: "ask_solution"}
      - say: "Try them a half size bigger."
        expect: {act: "learned"}
  - speaker: "Thiago"
    day: 2
    turns:
      - say: "The boots is squeezing my toes so much, they hurt"
        expect: {act: "suggest", matches: "bigger"}
      - say: "Valeu, thank you!"
        expect: {act: "welcome"}
  - speaker: "Siobhan"
    day: 3
    turns:
      - say: "These boots are far too loose, my heel's liftin' right out of them"
        expect: {not_act: "suggest", not_matches: "bigger"}
expect_knowledge:
  - {problem: "ski boots pinch my toes", cause: "not last a full day on the slopes", solution: "try them a half size bigger"}
