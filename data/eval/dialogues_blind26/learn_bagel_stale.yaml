# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Desislava teaches that a stale bagel can be toasted; Kelly gets it; a burnt bagel does not"
description: >
  Bagel bakery. A Bulgarian learner of English teaches the robot, on day 1, that a stale bagel is
  too hard to chew and that one can ask them to toast it. On day 2 a Liverpudlian says her bagel
  is not fresh (no word "stale") and must get the suggestion. On day 3 a bagel burnt black is a
  different problem and must not get it.
sessions:
  - speaker: Desislava
    day: 1
    turns:
      - say: "Ach, this is so annoying, really."
        expect: {act: ask_bothered}
      - say: "Yes, a little."
        expect: {act: ask_problem}
      - say: "My bagel is stale."
        expect: {act: ask_why}
      - say: "It is too hard to chew."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Ask them to toast it for you."
        expect: {act: learned}
  - speaker: Kelly
    day: 2
    turns:
      - say: "Me bagel's not fresh at all, la, it must be days old."
        expect: {act: suggest, matches: "toast"}
      - say: "Ta, that's dead good of ya. Merry Christmas!"
        expect: {act: welcome}
  - speaker: Besnik
    day: 3
    turns:
      - say: "My bagel is burnt black on one side."
        expect: {not_act: suggest, not_matches: "toast"}
expect_knowledge:
  - {problem: "bagel is stale", cause: "too hard to chew", solution: "ask them to toast it"}
