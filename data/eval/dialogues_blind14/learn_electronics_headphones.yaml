name: "blind14 electronics shop: headphones cutting out, turn the Bluetooth off and on"
description: >-
  Written blind on 2026-12-24. Ravi, outside the electronics shop, teaches that
  headphones cutting out mean you can't hear your music, and that turning the
  Bluetooth off and on again fixes it. On day 2 Jade, a rushed nurse on her break,
  says her earbuds keep dropping the sound and must be offered the Bluetooth fix.
  On day 3 Kev's headphones are too tight on his head, a different problem, and must
  not get it.
sessions:
  - speaker: Ravi
    day: 1
    turns:
      - say: "Ugh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My headphones keep cutting out."
        expect: {act: ask_why}
      - say: "I can't hear my music."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By turning the Bluetooth off and on again."
        expect: {act: learned}
  - speaker: Jade
    day: 2
    turns:
      - say: "I've got twenty minutes' break and the sound in my earbuds keeps dropping out every few seconds."
        expect: {act: suggest, matches: "bluetooth"}
      - say: "Ta, thanks."
        expect: {act: welcome}
  - speaker: Kev
    day: 3
    turns:
      - say: "These headphones are squeezing my head, they're way too tight."
        expect: {not_act: suggest, not_matches: "bluetooth"}
expect_knowledge:
  - {solution: "turn the Bluetooth off and on again"}
