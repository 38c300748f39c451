# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a cheese counter, Christmas Day evening, the mall open late.
# Teacher: Thibodeaux (Cajun). Day 2: Nok (Thai learner). Day 3: Bethan (Welsh valleys).
name: "blind35 cheese counter: Thibodeaux teaches what to do about runny brie, Nok benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (a cheddar gone rock hard)."
sessions:
  - speaker: "Thibodeaux"
    day: 1
    turns:
      - say: "Mais, cher, dis ain't right at all."
        expect: {act: "ask_bothered"}
      - say: "Yeah, sho' is, cher."
        expect: {act: "ask_problem"}
      - say: "Dat brie done gone all runny."
        expect: {act: "ask_why"}
      - say: "It's gonna make a mess all over my cheese board."
        expect: {act: "ask_solvable"}
      - say: "Oh yeah, I believe so."
        expect: {act: "ask_solution"}
      - say: "Put it in de fridge for an hour before you serve it."
        expect: {act: "learned"}
  - speaker: "Nok"
    day: 2
    turns:
      - say: "My camembert is too soft ka, it is melting out everywhere"
        expect: {act: "suggest", matches: "fridge"}
      - say: "Thank you ka."
        expect: {act: "welcome"}
  - speaker: "Bethan"
    day: 3
    turns:
      - say: "This cheddar've gone rock hard, I can't cut it, mun"
        expect: {not_act: "suggest", not_matches: "fridge"}
expect_knowledge:
  - {problem: "brie gone all runny", cause: "mess all over my cheese board", solution: "put it in the fridge for an hour"}
