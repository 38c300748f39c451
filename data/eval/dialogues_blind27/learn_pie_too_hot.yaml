# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Jethro learns about a too-hot pie, Gareth benefits, Farhana's cold pie is the opposite"
description: >
  Pie shop. A Devon farmer teaches that a pie too hot to eat burns your mouth, solved by cutting the
  lid open to let the steam out. A Cardiff bus driver has a scalding pie he can't bite; a Bangladeshi
  speaker's pie has gone cold, which must not get the steam advice.
sessions:
  - speaker: Jethro
    day: 1
    turns:
      - say: "Dear oh dear, 'tis always the same with me."
        expect: {act: ask_bothered}
      - say: "Ar, it is, yes."
        expect: {act: ask_problem}
      - say: "This pie's too hot to eat."
        expect: {act: ask_why}
      - say: "I'll burn me mouth on the gravy."
        expect: {act: ask_solvable}
      - say: "Course it is."
        expect: {act: ask_solution}
      - say: "Cut the lid open and let the steam out a bit."
        expect: {act: learned}
  - speaker: Gareth
    day: 2
    turns:
      - say: "This pie is boiling inside, butt, I can't even bite into it."
        expect: {act: suggest, matches: "steam"}
      - say: "Tidy, thanks a lot."
        expect: {act: welcome}
  - speaker: Farhana
    day: 3
    turns:
      - say: "My pie has gone completely cold while I was queuing for a drink."
        expect: {not_act: suggest, not_matches: "steam"}
expect_knowledge:
  - {problem: "pie too hot to eat", cause: "burn my mouth", solution: "cut the lid open and let the steam out"}
