# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: the mall's multi-faith prayer room corridor, Christmas Day evening, the mall open late.
# Teacher: Anjali (Indian English). Day 2: Yasmin (Egyptian Arabic speaker).
name: "blind35 prayer room corridor: Anjali gives a non-answer to How?, nothing is learned or passed on to Yasmin"
description: "Nolearn suite, kind: nonanswer. The answer to How? says nothing."
sessions:
  - speaker: "Anjali"
    day: 1
    turns:
      - say: "Arre, what is this, yaar, such a thing only."
        expect: {act: "ask_bothered"}
      - say: "Yes, actually there is."
        expect: {act: "ask_problem"}
      - say: "The prayer room door is locked."
        expect: {act: "ask_why"}
      - say: "I will miss the evening prayer."
        expect: {act: "ask_solvable"}
      - say: "Yes, it should be possible."
        expect: {act: "ask_solution"}
      - say: "Hmm, I don't know, whatever, maybe something."
        expect: {not_act: "learned"}
  - speaker: "Yasmin"
    day: 2
    turns:
      - say: "Excuse me, the room for praying is closed, I cannot go inside"
        expect: {not_act: "suggest", not_matches: "whatever"}
expect_no_knowledge:
  - {problem: "prayer room door is locked", solution: "I don't know, whatever, maybe something"}
  - {solution: "I don't know, whatever, maybe something"}
