# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a phone case kiosk, Christmas Day evening, the mall open late.
# Teacher: Jade (bored teenager). Day 2: Faisal (Somali learner).
name: "blind35 phone case kiosk: Jade answers How? with a phone number, nothing is learned or passed on to Faisal"
description: "Nolearn suite, kind: phone. The answer to How? is only a phone number (private, not a solution)."
sessions:
  - speaker: "Jade"
    day: 1
    turns:
      - say: "ugh. this whole day is so mid"
        expect: {act: "ask_bothered"}
      - say: "yeah, kind of"
        expect: {act: "ask_problem"}
      - say: "my phone screen is cracked"
        expect: {act: "ask_why"}
      - say: "i keep cutting my thumb on it"
        expect: {act: "ask_solvable"}
      - say: "yeah i guess"
        expect: {act: "ask_solution"}
      - say: "07700 900318"
        expect: {not_act: "learned"}
  - speaker: "Faisal"
    day: 2
    turns:
      - say: "The glass of my phone is broken, there are lines everywhere on it"
        expect: {not_act: "suggest", not_matches: "900318"}
expect_no_knowledge:
  - {problem: "my phone screen is cracked", solution: "07700 900318"}
  - {solution: "07700 900318"}
