# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Toddler soft play: a child scared of the noise, take him to the quiet corner"
description: "Aisha (Urdu speaker, with her toddler) teaches that her son is scared of the noise and won't play, and the quiet corner helps; Tom's little girl is frightened of the noise; Bev's grandson was scared last week but loves it now (trouble over)."
sessions:
  - speaker: Aisha
    day: 1
    turns:
      - say: "Oh, this is too much, really."
        expect: {act: ask_bothered}
      - say: "Yes, little bit."
        expect: {act: ask_problem}
      - say: "My son is scared of the noise."
        expect: {act: ask_why}
      - say: "He will not play, he only cries."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Take him to the quiet corner behind the ball pit."
        expect: {act: learned}
  - speaker: Tom
    day: 2
    turns:
      - say: "My little girl is frightened of all the noise in here."
        expect: {act: suggest, matches: "quiet corner"}
      - say: "Oh brilliant, thanks."
        expect: {act: welcome}
  - speaker: Bev
    day: 3
    turns:
      - say: "My grandson was scared of the noise last week, but he loves it now, bless him."
        expect: {not_act: suggest, not_matches: "quiet corner"}
expect_knowledge:
  - {problem: "son is scared of the noise", cause: "will not play", solution: "take him to the quiet corner"}
