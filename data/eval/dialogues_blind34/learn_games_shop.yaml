# Suite blind34 / learn_games_shop
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 tabletop games shop: Martin teaches asking for a spare piece, Brendan benefits, Priya found hers"
description: "Setting: the tabletop games shop. Teacher: a man with a stammer, written as he types. Day 2: a Newfoundlander. Day 3: a Tamil speaker whose missing piece has turned up."
sessions:
  - speaker: "Martin"
    day: 1
    turns:
      - say: "Oh f-f-for goodness' sake."
        expect: {act: "ask_bothered"}
      - say: "Y-yes, there is."
        expect: {act: "ask_problem"}
      - say: "There's a p-piece missing from the game."
        expect: {act: "ask_why"}
      - say: "We c-can't play it without it."
        expect: {act: "ask_solvable"}
      - say: "Yes, I th-think so."
        expect: {act: "ask_solution"}
      - say: "Ask the sh-shop for a spare piece from their b-box of spares."
        expect: {act: "learned"}
  - speaker: "Brendan"
    day: 2
    turns:
      - say: "Me youngster's board game is short a counter, b'y, there's one gone from the box"
        expect: {act: "suggest", matches: "spare"}
      - say: "Thanks a million, my son."
        expect: {act: "welcome"}
  - speaker: "Priya"
    day: 3
    turns:
      - say: "We found the missing piece under the sofa, so it is okay now"
        expect: {not_act: "suggest", not_matches: "spare"}
expect_knowledge:
  - {problem: "a piece missing from the game", cause: "can't play it", solution: "ask the shop for a spare piece"}
