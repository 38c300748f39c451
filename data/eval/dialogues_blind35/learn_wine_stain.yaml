# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a dry cleaner, Christmas Day evening, the mall open late.
# Teacher: Lupita (Mexican Spanish speaker). Day 2: Karim (Egyptian Arabic speaker). Day 3: Shaz (a bit tipsy after the office party).
name: "blind35 dry cleaner: Lupita teaches what to do about red wine on a jumper, Karim benefits"
description: "Learning suite. Day 3 is the same trouble already over (the wine is already out)."
sessions:
  - speaker: "Lupita"
    day: 1
    turns:
      - say: "Ay, no, que horror. Not today, please."
        expect: {act: "ask_bothered"}
      - say: "Yes, is something, yes."
        expect: {act: "ask_problem"}
      - say: "I have red wine on my Christmas jumper."
        expect: {act: "ask_why"}
      - say: "The stain will stay there forever."
        expect: {act: "ask_solvable"}
      - say: "Yes, claro."
        expect: {act: "ask_solution"}
      - say: "Put salt on it quick and bring it in tomorrow."
        expect: {act: "learned"}
  - speaker: "Karim"
    day: 2
    turns:
      - say: "Wallahi, I spilled the wine on my shirt, yaani a big red mark"
        expect: {act: "suggest", matches: "salt"}
      - say: "Shukran, thank you habibi."
        expect: {act: "welcome"}
  - speaker: "Shaz"
    day: 3
    turns:
      - say: "I got the wine out of me top already... all gone, look, good as new, hic"
        expect: {not_act: "suggest", not_matches: "salt"}
expect_knowledge:
  - {problem: "red wine on my Christmas jumper", cause: "stain will stay forever", solution: "put salt on it"}
