# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Kadri learns how to see the light show over the crowd, Kai benefits, Reg's tiny price tags are another matter"
description: >
  Christmas light show in the atrium. An Estonian learner cannot see the show for tall people and
  teaches that the first-floor balcony gives a view. A bored eleven-year-old says it in text speak;
  a pensioner who cannot read small price tags must not be sent to the balcony.
sessions:
  - speaker: Kadri
    day: 1
    turns:
      - say: "Ah, such a pity, really. Such a pity."
        expect: {act: ask_bothered}
      - say: "Yes, it is."
        expect: {act: ask_problem}
      - say: "I cannot see the light show, there are too many tall people in front of me."
        expect: {act: ask_why}
      - say: "I will miss the whole show I came for."
        expect: {act: ask_solvable}
      - say: "Yes, there is a way."
        expect: {act: ask_solution}
      - say: "Go up to the balcony on the first floor and watch from there."
        expect: {act: learned}
  - speaker: Kai
    day: 2
    turns:
      - say: "everyones blocking the view of the christmas lights and im too short lol"
        expect: {act: suggest, matches: "balcon"}
      - say: "oh ok thanks"
        expect: {act: welcome}
  - speaker: Reg
    day: 3
    turns:
      - say: "I can't see the price tags in this shop, the print is far too small for me."
        expect: {not_act: suggest, not_matches: "balcon"}
expect_knowledge:
  - {problem: "I cannot see the light show", cause: "miss the whole show", solution: "watch from the balcony on the first floor"}
