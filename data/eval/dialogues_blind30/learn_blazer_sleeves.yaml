# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A mum talking to her kids teaches tacking up long blazer sleeves; a Tamil speaker benefits"
description: "Setting: school uniform shop. Day 1 Stacey (mum talking to her kids) teaches, in the pattern of the background's first conversation: problem 'blazer sleeves too long', cause 'filthy dangling in his dinner', solution 'turn them up and tack them with a few stitches'. Day 2 Kavitha (Tamil speaker) states the same problem in other words and must get the suggestion. Day 3 Sean (dad) has a near miss (too tight at the shoulders, not too long) and must not get it."
sessions:
  - speaker: "Stacey"
    day: 1
    turns:
      - say: "Oh for goodness' sake. Harvey, get down off there!"
        expect: {act: ask_bothered}
      - say: "Yes. Sorry, yes."
        expect: {act: ask_problem}
      - say: "The blazer sleeves are way too long on him, look."
        expect: {act: ask_why}
      - say: "They'll be filthy in a week, dangling in his dinner. Harvey, I said no!"
        expect: {act: ask_solvable}
      - say: "Yeah, it can."
        expect: {act: ask_solution}
      - say: "Turn them up and tack them with a few stitches, then let them down when he grows."
        expect: {act: learned}
  - speaker: "Kavitha"
    day: 2
    turns:
      - say: "The arms of this school jacket are very long on my son, they cover his hands fully."
        expect: {act: suggest, matches: "tack|stitch|turn (them|it) up"}
      - say: "Oh, thank you, nandri."
        expect: {act: welcome}
  - speaker: "Sean"
    day: 3
    turns:
      - say: "This blazer's too tight across his shoulders, he can't lift his arms."
        expect: {not_act: suggest, not_matches: "tack|stitch|turn (them|it) up"}
expect_knowledge:
  - {problem: "blazer sleeves too long", cause: "filthy dangling in his dinner", solution: "turn them up and tack them with a few stitches"}
