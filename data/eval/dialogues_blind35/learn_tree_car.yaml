# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a garden centre's Christmas tree lot, Christmas Day evening, the mall open late.
# Teacher: Maarten (Dutch learner). Day 2: Dave (Yorkshire). Day 3: Remy (Cajun).
name: "blind35 Christmas tree lot: Maarten teaches what to do when the tree won't fit in the car, Dave benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (the tree dropping needles)."
sessions:
  - speaker: "Maarten"
    day: 1
    turns:
      - say: "Ach, this is really not so handy."
        expect: {act: "ask_bothered"}
      - say: "Yes, indeed there is."
        expect: {act: "ask_problem"}
      - say: "The Christmas tree does not fit in my car."
        expect: {act: "ask_why"}
      - say: "I cannot get it home to the kids."
        expect: {act: "ask_solvable"}
      - say: "Yes, sure."
        expect: {act: "ask_solution"}
      - say: "Ask them to net it and tie it on the roof."
        expect: {act: "learned"}
  - speaker: "Dave"
    day: 2
    turns:
      - say: "This spruce is far too big for t'hatchback, it'll never go in"
        expect: {act: "suggest", matches: "roof"}
      - say: "Champion, ta very much."
        expect: {act: "welcome"}
  - speaker: "Remy"
    day: 3
    turns:
      - say: "Mais, my tree is droppin' needles all over de floor"
        expect: {not_act: "suggest", not_matches: "roof"}
expect_knowledge:
  - {problem: "Christmas tree does not fit in my car", cause: "can't get it home", solution: "net it and tie it on the roof"}
