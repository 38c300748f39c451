# Suite blind34 / learn_sushi_conveyor
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 sushi conveyor: Wing teaches asking the chef when plates go too fast, Dale benefits, Priya's belt has stopped"
description: "Setting: the sushi conveyor restaurant. Teacher: a Cantonese speaker. Day 2: a Texan. Day 3: a Tamil speaker with a different problem (the belt has stopped)."
sessions:
  - speaker: "Wing"
    day: 1
    turns:
      - say: "Aiya, really so troublesome ah."
        expect: {act: "ask_bothered"}
      - say: "Yes, got one thing."
        expect: {act: "ask_problem"}
      - say: "The plates on the belt go too fast."
        expect: {act: "ask_why"}
      - say: "The food go past before I can take it."
        expect: {act: "ask_solvable"}
      - say: "Yes, can solve."
        expect: {act: "ask_solution"}
      - say: "Ask the chef to pass you the plate."
        expect: {act: "learned"}
  - speaker: "Dale"
    day: 2
    turns:
      - say: "Dang sushi's zippin' by quicker'n I can grab it"
        expect: {act: "suggest", matches: "chef"}
      - say: "Much obliged."
        expect: {act: "welcome"}
  - speaker: "Priya"
    day: 3
    turns:
      - say: "The belt is stopped, nothing is coming round at all"
        expect: {not_act: "suggest", not_matches: "chef"}
expect_knowledge:
  - {problem: "plates on the belt go too fast", cause: "food goes past before I can take it", solution: "ask the chef to pass the plate"}
