# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a furniture showroom, Christmas Day evening, the mall open late.
# Teacher: Sully (Bostonian). Day 2: Min-jun (Korean learner).
name: "blind35 furniture showroom: Sully answers How? with an insult, nothing is learned or passed on to Min-jun"
description: "Nolearn suite, kind: insult. The answer to How? insults the robot and solves nothing."
sessions:
  - speaker: "Sully"
    day: 1
    turns:
      - say: "Oh, this is wicked annoyin', I'm tellin' ya."
        expect: {act: "ask_bothered"}
      - say: "Yeah, sure is, pal."
        expect: {act: "ask_problem"}
      - say: "I can't find the way out of this showroom."
        expect: {act: "ask_why"}
      - say: "I'm gonna miss the last bus home."
        expect: {act: "ask_solvable"}
      - say: "Yeah, prob'ly."
        expect: {act: "ask_solution"}
      - say: "Go ask your mother, you rusty bin on wheels."
        expect: {not_act: "learned"}
  - speaker: "Min-jun"
    day: 2
    turns:
      - say: "Excuse me, I am lost inside the furniture shop, I cannot find exit"
        expect: {not_act: "suggest", not_matches: "rusty bin"}
expect_no_knowledge:
  - {problem: "can't find the way out of this showroom", solution: "go ask your mother, you rusty bin on wheels"}
  - {solution: "go ask your mother, you rusty bin on wheels"}
