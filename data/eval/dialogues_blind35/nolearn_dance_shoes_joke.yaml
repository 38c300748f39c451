# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a dance school, Christmas Day evening, the mall open late.
# Teacher: Morag (Aberdonian, Doric). Day 2: Elif (Turkish learner).
name: "blind35 dance school: Morag answers How? with a joke, nothing is learned or passed on to Elif"
description: "Nolearn suite, kind: joke. The answer to How? is a joke, not a solution."
sessions:
  - speaker: "Morag"
    day: 1
    turns:
      - say: "Och, this is jist affa, so it is."
        expect: {act: "ask_bothered"}
      - say: "Aye, there is, ken."
        expect: {act: "ask_problem"}
      - say: "My wee quine's tap shoes are ower tight on her."
        expect: {act: "ask_why"}
      - say: "Her taes'll be black an blue by the end o the show."
        expect: {act: "ask_solvable"}
      - say: "Aye, surely."
        expect: {act: "ask_solution"}
      - say: "Get her feet shrunk at the dry cleaner's next door, ha ha!"
        expect: {not_act: "learned"}
  - speaker: "Elif"
    day: 2
    turns:
      - say: "My daughter's dance shoes are too small, they squeeze her toes and she is crying"
        expect: {not_act: "suggest", not_matches: "shrunk"}
expect_no_knowledge:
  - {problem: "tap shoes are too tight", solution: "get her feet shrunk at the dry cleaner's"}
  - {solution: "get her feet shrunk at the dry cleaner's"}
