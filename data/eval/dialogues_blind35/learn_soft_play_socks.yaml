# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a kids' soft play, Christmas Day evening, the mall open late.
# Teacher: Gemma (a mum interrupted mid-sentence by her toddler). Day 2: Hodan (Somali learner). Day 3: Zsofi (Hungarian learner).
name: "blind35 soft play: Gemma teaches what to do when the kids have no socks, Hodan benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (a shoe lost in the ball pit)."
sessions:
  - speaker: "Gemma"
    day: 1
    turns:
      - say: "Oh my days, I swear - Oscar, put that DOWN - honestly."
        expect: {act: "ask_bothered"}
      - say: "Yeah, there is - sorry - yes."
        expect: {act: "ask_problem"}
      - say: "The kids have got no socks on - Oscar, wait - none at all."
        expect: {act: "ask_why"}
      - say: "They won't let them into the soft play without socks."
        expect: {act: "ask_solvable"}
      - say: "Yeah - Oscar! - yeah, it is."
        expect: {act: "ask_solution"}
      - say: "By buying them grippy socks at the front desk, they're two quid."
        expect: {act: "learned"}
  - speaker: "Hodan"
    day: 2
    turns:
      - say: "My two boys came in their slippers, they are not wearing socks"
        expect: {act: "suggest", matches: "grippy"}
      - say: "Thank you, mahadsanid."
        expect: {act: "welcome"}
  - speaker: "Zsofi"
    day: 3
    turns:
      - say: "My son has lost one of his shoes in the ball pit"
        expect: {not_act: "suggest", not_matches: "grippy"}
expect_knowledge:
  - {problem: "kids have got no socks on", cause: "won't let them into the soft play", solution: "buy grippy socks at the front desk"}
