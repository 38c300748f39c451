# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Elina learns about a streaky spray tan, Yadira benefits, Milica's perfect tan needs nothing"
description: >
  Tanning salon. A Latvian learner teaches that a streaky spray tan means looking stripy at the
  party, solved by rubbing the dark streaks with an exfoliating mitt. A Puerto Rican speaker's
  self-tan came out blotchy; a Serbian speaker's tan has not one streak (negated trouble).
sessions:
  - speaker: Elina
    day: 1
    turns:
      - say: "Oh no, no, no. Why always me?"
        expect: {act: ask_bothered}
      - say: "Yes, something, yes."
        expect: {act: ask_problem}
      - say: "My spray tan has gone streaky."
        expect: {act: ask_why}
      - say: "I will look stripy at the party tonight."
        expect: {act: ask_solvable}
      - say: "Yes, I think yes."
        expect: {act: ask_solution}
      - say: "Rub the dark streaks with an exfoliating mitt."
        expect: {act: learned}
  - speaker: Yadira
    day: 2
    turns:
      - say: "Ay, my self-tan came out all blotchy, I look like a zebra."
        expect: {act: suggest, matches: "mitt"}
      - say: "Oh thank you, bendito!"
        expect: {act: welcome}
  - speaker: Milica
    day: 3
    turns:
      - say: "My spray tan came out perfect this time, not one streak anywhere."
        expect: {not_act: suggest, not_matches: "mitt"}
expect_knowledge:
  - {problem: "spray tan has gone streaky", cause: "look stripy at the party", solution: "rub with an exfoliating mitt"}
