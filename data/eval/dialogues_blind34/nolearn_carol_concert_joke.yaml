# Suite blind34 / nolearn_carol_concert_joke
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 carol concert: Brendan answers How? with a joke, nothing is learned, Agnieszka gets no such suggestion"
description: "Setting: the carol concert in the atrium. Teacher: a Newfoundlander, whose answer to How? is a joke. Day 2: a Polish speaker with the same problem."
sessions:
  - speaker: "Brendan"
    day: 1
    turns:
      - say: "Lard tunderin' Jesus."
        expect: {act: "ask_bothered"}
      - say: "Yes b'y, there is."
        expect: {act: "ask_problem"}
      - say: "I can't hear the choir from back here."
        expect: {act: "ask_why"}
      - say: "I'll miss all the carols I came for."
        expect: {act: "ask_solvable"}
      - say: "Sure it is."
        expect: {act: "ask_solution"}
      - say: "Get Santa to lend me a reindeer so I can fly in over everyone's heads, ha!"
        expect: {not_act: "learned"}
  - speaker: "Agnieszka"
    day: 2
    turns:
      - say: "From here I don't hear the singing at all, it is too far"
        expect: {not_act: "suggest", not_matches: "reindeer"}
expect_no_knowledge:
  - {problem: "can't hear the choir", solution: "get Santa to lend me a reindeer"}
  - {solution: "get Santa to lend me a reindeer"}
