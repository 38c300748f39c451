# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a paint-mixing counter in a DIY shop, Christmas Day evening, the mall open late.
# Teacher: Kev (Bristolian). Day 2: Taras (Ukrainian learner). Day 3: Bence (Hungarian learner).
name: "blind35 paint-mixing counter: Kev teaches what to do when the paint doesn't match the wall, Taras benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (paint spilled on shoes)."
sessions:
  - speaker: "Kev"
    day: 1
    turns:
      - say: "Gert annoyin', this is."
        expect: {act: "ask_bothered"}
      - say: "Yeah, 'tis, my lover."
        expect: {act: "ask_problem"}
      - say: "This paint don't match the wall."
        expect: {act: "ask_why"}
      - say: "The patch'll show up a mile off."
        expect: {act: "ask_solvable"}
      - say: "Yeah, reckon so."
        expect: {act: "ask_solution"}
      - say: "Bring in a chip of the old paint so they can scan it."
        expect: {act: "learned"}
  - speaker: "Taras"
    day: 2
    turns:
      - say: "The colour in my tin is different from my wall, it looks wrong"
        expect: {act: "suggest", matches: "chip"}
      - say: "Thank you, very helpful."
        expect: {act: "welcome"}
  - speaker: "Bence"
    day: 3
    turns:
      - say: "I have spilled the paint on my shoes"
        expect: {not_act: "suggest", not_matches: "chip"}
expect_knowledge:
  - {problem: "paint don't match the wall", cause: "patch will show", solution: "bring a chip of the old paint to scan"}
