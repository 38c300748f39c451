# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Shaz teaches about mats on the ice slide are wet at the outdoor ice slide, Jacques benefits"
description: "Setting: outdoor ice slide. Teacher Shaz (Essex) on day 1; Jacques (Canadian) states the same problem in other words on day 2; Kelly (shift worker on a break) on day 3 is a near miss: same trouble, already over."
sessions:
  - speaker: "Shaz"
    turns:
      - say: "Honestly, what a palaver this is."
        expect: {act: ask_bothered}
      - say: "Yeah, go on then."
        expect: {act: ask_problem}
      - say: "The mats on the ice slide are soaking wet."
        expect: {act: ask_why}
      - say: "Me jeans get soaked right through and I'm freezing after."
        expect: {act: ask_solvable}
      - say: "Course it is."
        expect: {act: ask_solution}
      - say: "Sit on a bin bag on top of the mat, the kiosk gives them out free."
        expect: {act: learned}
  - speaker: "Jacques"
    day: 2
    turns:
      - say: "Those sliding mats are totally drenched, eh."
        expect: {act: suggest, matches: "bin bag"}
      - say: "Thanks a bunch!"
        expect: {act: welcome}
  - speaker: "Kelly"
    day: 3
    turns:
      - say: "The mats on the slide were wet earlier but they've swapped them for dry ones now."
        expect: {not_act: suggest, not_matches: "bin bag"}
expect_knowledge:
  - {problem: "mats on the ice slide are wet", cause: "jeans get soaked", solution: "sit on a bin bag"}
