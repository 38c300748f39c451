# Suite blind34 / nolearn_gift_wrapping_insult
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 gift-wrapping station: Callum answers How? with an insult, nothing is learned, Ayodele gets no such suggestion"
description: "Setting: the gift-wrapping station. Teacher: a Glaswegian, whose answer to How? is an insult to the robot. Day 2: a Yoruba speaker with the same problem."
sessions:
  - speaker: "Callum"
    day: 1
    turns:
      - say: "Aw, fur God's sake, man."
        expect: {act: "ask_bothered"}
      - say: "Aye, there is."
        expect: {act: "ask_problem"}
      - say: "The sellotape keeps stickin' tae itsel."
        expect: {act: "ask_why"}
      - say: "Ah cannae get the presents wrapped."
        expect: {act: "ask_solvable"}
      - say: "Aye, suppose."
        expect: {act: "ask_solution"}
      - say: "Ask somebody less thick than you, ya useless heap o scrap."
        expect: {not_act: "learned"}
  - speaker: "Ayodele"
    day: 2
    turns:
      - say: "This tape is sticking to itself every time, I can't find the end of it"
        expect: {not_act: "suggest", not_matches: "less thick|heap o|useless"}
expect_no_knowledge:
  - {problem: "sellotape keeps sticking to itself", solution: "ask somebody less thick than you"}
  - {solution: "ask somebody less thick than you"}
