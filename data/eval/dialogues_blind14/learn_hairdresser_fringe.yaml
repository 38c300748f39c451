name: "blind14 hairdresser: a fringe in the eyes, pinned back with a clip"
description: >-
  Written blind on 2026-12-24. Bronwen, waiting at the hairdresser's, teaches that a
  fringe falling in your eyes means you can't see, and that a hair clip pins it back.
  On day 2 Dev, at the barber's next door, says the same trouble in his own words and
  must be offered the clip. On day 3 Maureen's glasses keep sliding down her nose,
  which sounds alike but is a different problem, and must not get the clip.
sessions:
  - speaker: Bronwen
    day: 1
    turns:
      - say: "Oh, this is doing my head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My fringe keeps falling in my eyes."
        expect: {act: ask_why}
      - say: "I can't see where I'm going."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By pinning it back with a hair clip."
        expect: {act: learned}
  - speaker: Dev
    day: 2
    turns:
      - say: "My hair's grown that long it keeps flopping down over my face and I can't see a thing."
        expect: {act: suggest, matches: "clip"}
      - say: "Thanks."
        expect: {act: welcome}
  - speaker: Maureen
    day: 3
    turns:
      - say: "My glasses keep sliding down my nose."
        expect: {not_act: suggest, not_matches: "clip"}
expect_knowledge:
  - {solution: "pin it back with a hair clip"}
