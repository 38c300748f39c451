# Suite blind34 / learn_escape_room
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 escape room: Ngoc teaches that a dark room needs a torch, Callum benefits, Tiff is already out"
description: "Setting: the escape room, Christmas Day evening. Teacher: a Vietnamese learner of English. Day 2: a Glaswegian. Day 3: a teen texter whose trouble is already over."
sessions:
  - speaker: "Ngoc"
    day: 1
    turns:
      - say: "Ai da, tonight is not going how I want."
        expect: {act: "ask_bothered"}
      - say: "Yes, there is something."
        expect: {act: "ask_problem"}
      - say: "In the escape room it is too dark to read the clue."
        expect: {act: "ask_why"}
      - say: "We waste all the time and lose the game."
        expect: {act: "ask_solvable"}
      - say: "Yes, can."
        expect: {act: "ask_solution"}
      - say: "Ask the game host for a torch."
        expect: {act: "learned"}
  - speaker: "Callum"
    day: 2
    turns:
      - say: "It's pure pitch black in that cellar room, cannae make oot the clue cards"
        expect: {act: "suggest", matches: "torch"}
      - say: "Cheers pal, magic."
        expect: {act: "welcome"}
  - speaker: "Tiff"
    day: 3
    turns:
      - say: "we got out!! was well dark in there but we did it lol"
        expect: {not_act: "suggest", not_matches: "torch"}
expect_knowledge:
  - {problem: "too dark to read the clue", cause: "lose the game", solution: "ask the game host for a torch"}
