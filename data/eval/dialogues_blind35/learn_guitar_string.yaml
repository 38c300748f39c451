# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a music instrument shop, Christmas Day evening, the mall open late.
# Teacher: Rhys (Welsh valleys). Day 2: Kayden (bored teenager). Day 3: Shirin (Farsi learner).
name: "blind35 music shop: Rhys teaches what to do about a snapped guitar string, Kayden benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (a guitar out of tune)."
sessions:
  - speaker: "Rhys"
    day: 1
    turns:
      - say: "Oh, there's tidy, innit. Just my luck, mun."
        expect: {act: "ask_bothered"}
      - say: "Yeah, there is, butt."
        expect: {act: "ask_problem"}
      - say: "My guitar string have snapped."
        expect: {act: "ask_why"}
      - say: "I won't be able to play at the carol service in chapel after."
        expect: {act: "ask_solvable"}
      - say: "Oh aye, easy."
        expect: {act: "ask_solution"}
      - say: "By buying a spare set of strings off the counter by there."
        expect: {act: "learned"}
  - speaker: "Kayden"
    day: 2
    turns:
      - say: "bruh the top E on my guitar just went ping and broke"
        expect: {act: "suggest", matches: "spare"}
      - say: "k thanks i guess"
        expect: {act: "welcome"}
  - speaker: "Shirin"
    day: 3
    turns:
      - say: "My guitar sounds very strange, I think it is out of tune"
        expect: {not_act: "suggest", not_matches: "spare"}
expect_knowledge:
  - {problem: "guitar string snapped", cause: "can't play at the carol service", solution: "buy a spare set of strings"}
