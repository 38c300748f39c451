# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a party supplies shop, Christmas Day evening, the mall open late.
# Teacher: Emeka (Nigerian Pidgin). Day 2: Dariush (Farsi learner). Day 3: Stacey (Mancunian).
name: "blind35 party supplies: Emeka teaches what to do when balloons keep popping, Dariush benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (no balloons left to buy)."
sessions:
  - speaker: "Emeka"
    day: 1
    turns:
      - say: "Haba! Wetin be dis one now?"
        expect: {act: "ask_bothered"}
      - say: "Yes o, something dey."
        expect: {act: "ask_problem"}
      - say: "The balloons dey pop every time I blow dem."
        expect: {act: "ask_why"}
      - say: "Nothing go remain for my daughter party."
        expect: {act: "ask_solvable"}
      - say: "Yes, e fit."
        expect: {act: "ask_solution"}
      - say: "Blow dem only three quarters full, no blow am too much."
        expect: {act: "learned"}
  - speaker: "Dariush"
    day: 2
    turns:
      - say: "Every balloon I fill up, it bursts in my face, bang"
        expect: {act: "suggest", matches: "quarter"}
      - say: "Merci, thank you very much."
        expect: {act: "welcome"}
  - speaker: "Stacey"
    day: 3
    turns:
      - say: "They've sold out of balloons, there's none left on the shelf, our kid"
        expect: {not_act: "suggest", not_matches: "quarter"}
expect_knowledge:
  - {problem: "balloons pop every time I blow them", cause: "nothing left for my daughter's party", solution: "blow them only three quarters full"}
