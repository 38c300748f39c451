name: "blind16: Margaret teaches blotting paper for a smudging fountain pen, Jomar benefits, Kev's empty pen is different"
description: >
  Stationery shop. Day 1 Margaret (older, formal) says her fountain pen keeps smudging, her
  Christmas cards will look messy, and pressing blotting paper on each card helps. Day 2 Jomar
  (Filipino English) says the ink smears on his cards. Day 3 Kev's pen has run out of ink, which
  blotting does not fix.
sessions:
  - speaker: Margaret
    day: 1
    turns:
      - say: "Oh, this really is most vexing."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My fountain pen keeps smudging."
        expect: {act: ask_why}
      - say: "My Christmas cards will look messy."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By pressing blotting paper on each card."
        expect: {act: learned}
  - speaker: Jomar
    day: 2
    turns:
      - say: "The ink is smearing on my cards po when I write, my pen smudges."
        expect: {act: suggest, matches: "blot"}
      - say: "Thank you po."
        expect: {act: welcome}
  - speaker: Kev
    day: 3
    turns:
      - say: "My pen's run out of ink halfway through the cards."
        expect: {not_act: suggest, not_matches: "blot"}
expect_knowledge:
  - {solution: "pressing blotting paper on each card"}
