# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Dave at the bike repair stand teaches about a slipping chain; Priya benefits; a chain already fixed is left alone"
description: >
  Brummie cyclist Dave complains, then teaches that a chain that keeps slipping off means he can't
  ride home, and that tightening the back wheel fixes it. Next day Priya (Indian English) says the
  same in her own words and must be told to tighten the back wheel. On day 3 Gary's chain came off
  but has already been fixed, so nothing may be suggested.
sessions:
  - speaker: Dave
    day: 1
    turns:
      - say: "Oh, for crying out loud, bab."
        expect: {act: ask_bothered}
      - say: "Yeah, a bit."
        expect: {act: ask_problem}
      - say: "My chain keeps slipping off."
        expect: {act: ask_why}
      - say: "I can't ride home."
        expect: {act: ask_solvable}
      - say: "Yes, I reckon so."
        expect: {act: ask_solution}
      - say: "By tightening the back wheel."
        expect: {act: learned}
  - speaker: Priya
    day: 2
    turns:
      - say: "The chain of my cycle is slipping off again and again."
        expect: {act: suggest, matches: "tighten"}
      - say: "Thank you so much."
        expect: {act: welcome}
  - speaker: Gary
    day: 3
    turns:
      - say: "My chain slipped off this morning, but the lad at the stand has already fixed it."
        expect: {not_act: suggest, not_matches: "tighten"}
expect_knowledge:
  - {problem: "chain keeps slipping off", cause: "can't ride home", solution: "tighten the back wheel"}
