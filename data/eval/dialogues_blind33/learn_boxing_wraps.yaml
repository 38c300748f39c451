# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Chinedu teaches that loose hand wraps want taping down; Darnell benefits"
description: "Boxing gym. An Igbo speaker teaches; a Chicago bus driver has wraps that unravel; a Kerry farmer's smelly gloves are a different trouble."
sessions:
  - speaker: "Chinedu"
    day: 1
    turns:
      - say: "Ah, this evening is somehow o."
        expect: {act: ask_bothered}
      - say: "Yes na, something is disturbing me."
        expect: {act: ask_problem}
      - say: "My hand wraps keep coming loose in the middle of the round."
        expect: {act: ask_why}
      - say: "My knuckles will get injured when I punch the bag."
        expect: {act: ask_solvable}
      - say: "Yes, it can be solved."
        expect: {act: ask_solution}
      - say: "Put a strip of athletic tape over the end of the wrap."
        expect: {act: learned}
  - speaker: "Darnell"
    day: 2
    turns:
      - say: "These wraps unravel on me every dang time I hit the heavy bag, they just come undone."
        expect: {act: suggest, matches: "tape"}
      - say: "Thanks buddy, appreciate it."
        expect: {act: welcome}
  - speaker: "Padraig"
    day: 3
    turns:
      - say: "Me boxing gloves do smell something awful inside, like a wet sheepdog."
        expect: {not_act: suggest, not_matches: "tape"}
expect_knowledge:
  - {problem: "hand wraps come loose", cause: "knuckles get injured", solution: "put athletic tape over the end of the wrap"}
