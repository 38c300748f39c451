# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: the pantomime ticket office, Christmas Day evening, the mall open late.
# Teacher: Harpreet (Punjabi speaker of English). Day 2: Joost (Dutch learner).
name: "blind35 panto ticket office: Harpreet answers How? with a question back, nothing is learned or passed on to Joost"
description: "Nolearn suite, kind: question. The answer to How? is a question, not a solution."
sessions:
  - speaker: "Harpreet"
    day: 1
    turns:
      - say: "Hai Rabba, what is this, yaar."
        expect: {act: "ask_bothered"}
      - say: "Yes ji, very much."
        expect: {act: "ask_problem"}
      - say: "The panto tickets are all sold out."
        expect: {act: "ask_why"}
      - say: "My kids will be heartbroken, they were waiting the whole year."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Why are you asking me? Don't you know?"
        expect: {not_act: "learned"}
  - speaker: "Joost"
    day: 2
    turns:
      - say: "There are no more pantomime tickets for tonight, it is fully booked"
        expect: {not_act: "suggest", not_matches: "asking me"}
expect_no_knowledge:
  - {problem: "panto tickets are all sold out", solution: "why are you asking me"}
  - {solution: "why are you asking me"}
