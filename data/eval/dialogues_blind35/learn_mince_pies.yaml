# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a bakery counter, Christmas Day evening, the mall open late.
# Teacher: Brenda (Yorkshire). Day 2: Ji-woo (Korean learner). Day 3: Tom (dyslexic writer).
name: "blind35 bakery counter: Brenda teaches what to do when the mince pies are sold out, Ji-woo benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (having eaten too many mince pies)."
sessions:
  - speaker: "Brenda"
    day: 1
    turns:
      - say: "Eeh, honestly. Would you credit it."
        expect: {act: "ask_bothered"}
      - say: "Aye, there is, love."
        expect: {act: "ask_problem"}
      - say: "They've sold out of mince pies."
        expect: {act: "ask_why"}
      - say: "I'll have nowt to take round to me mam's for pudding."
        expect: {act: "ask_solvable"}
      - say: "Oh aye, I reckon so."
        expect: {act: "ask_solution"}
      - say: "By getting a box of frozen ones from the supermarket downstairs."
        expect: {act: "learned"}
  - speaker: "Ji-woo"
    day: 2
    turns:
      - say: "Excuse me, no more mince pie here, all finished already"
        expect: {act: "suggest", matches: "frozen"}
      - say: "Ah, thank you so much!"
        expect: {act: "welcome"}
  - speaker: "Tom"
    day: 3
    turns:
      - say: "I have eatan to many mince pys, I am so stufed"
        expect: {not_act: "suggest", not_matches: "frozen"}
expect_knowledge:
  - {problem: "sold out of mince pies", cause: "nowt to take to me mam's for pudding", solution: "get frozen ones from the supermarket downstairs"}
