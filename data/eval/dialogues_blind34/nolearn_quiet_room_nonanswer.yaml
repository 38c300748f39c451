# Suite blind34 / nolearn_quiet_room_nonanswer
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 quiet room: Gary answers How? with a shrug, nothing is learned, Ngoc gets no such suggestion"
description: "Setting: the quiet room. Teacher: a voice-to-text user (no punctuation, homophones), whose answer to How? says nothing. Day 2: a Vietnamese speaker with the same problem."
sessions:
  - speaker: "Gary"
    day: 1
    turns:
      - say: "oh for crying out loud"
        expect: {act: "ask_bothered"}
      - say: "yeah there is actually"
        expect: {act: "ask_problem"}
      - say: "the quiet room is to noisy"
        expect: {act: "ask_why"}
      - say: "my son gets over whelmed and starts crying"
        expect: {act: "ask_solvable"}
      - say: "yes i think so"
        expect: {act: "ask_solution"}
      - say: "i dont know really whatever i suppose"
        expect: {not_act: "learned"}
  - speaker: "Ngoc"
    day: 2
    turns:
      - say: "Quiet room is very loud tonight, my daughter cannot relax"
        expect: {not_act: "suggest", not_matches: "whatever"}
expect_no_knowledge:
  - {problem: "quiet room is too noisy", solution: "i dont know really whatever i suppose"}
  - {solution: "i dont know really whatever i suppose"}
  - {solution: "whatever"}
