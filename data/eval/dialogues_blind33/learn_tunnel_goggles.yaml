# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Aigerim teaches that fogging goggles want baby shampoo on the lenses; Dolores benefits"
description: "Indoor skydiving tunnel. A Kazakh learner teaches; a Baltimore crab cook's glasses steam up in the air; a Cardiff student's goggles pinch, a different trouble."
sessions:
  - speaker: "Aigerim"
    day: 1
    turns:
      - say: "Oh, today is not so good for me."
        expect: {act: ask_bothered}
      - say: "Yes, a little bit it is."
        expect: {act: ask_problem}
      - say: "My goggles fog up inside the tunnel."
        expect: {act: ask_why}
      - say: "I will not see the instructor signals and I will crash into the wall."
        expect: {act: ask_solvable}
      - say: "Yes, is possible."
        expect: {act: ask_solution}
      - say: "Rub one drop of baby shampoo on the lenses and rinse it."
        expect: {act: learned}
  - speaker: "Dolores"
    day: 2
    turns:
      - say: "Hon, these glasses they give ya steam right up once I'm in the air, I can't see nothin."
        expect: {act: suggest, matches: "shampoo"}
      - say: "Aw, thanks hon."
        expect: {act: welcome}
  - speaker: "Rhys"
    day: 3
    turns:
      - say: "my goggles are dead tight, they're pinching the top of my nose, like"
        expect: {not_act: suggest, not_matches: "shampoo"}
expect_knowledge:
  - {problem: "goggles fog up", cause: "crash into the wall", solution: "rub baby shampoo on the lenses"}
