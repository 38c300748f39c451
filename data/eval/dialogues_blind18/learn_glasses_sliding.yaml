# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Margaret at the optician teaches about sliding glasses; Li Wei benefits; an absent husband's glasses are left alone"
description: >
  Elderly Margaret teaches that glasses sliding down her nose stop her reading the price labels, and
  that the optician can adjust the nose pads. Next day Li Wei (Chinese learner of English) says his
  glasses always fall down from his nose and must be told about the nose pads. On day 3 Brenda talks
  about her husband's glasses, but he is at home: nothing may be suggested.
sessions:
  - speaker: Margaret
    day: 1
    turns:
      - say: "Oh dear, oh dear."
        expect: {act: ask_bothered}
      - say: "Yes, I'm afraid so."
        expect: {act: ask_problem}
      - say: "My glasses keep sliding down my nose."
        expect: {act: ask_why}
      - say: "I can't read the price labels."
        expect: {act: ask_solvable}
      - say: "I should think so, yes."
        expect: {act: ask_solution}
      - say: "Ask the optician to adjust the nose pads."
        expect: {act: learned}
  - speaker: Li Wei
    day: 2
    turns:
      - say: "My glasses always fall down from my nose, very annoying."
        expect: {act: suggest, matches: "nose pad"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: Brenda
    day: 3
    turns:
      - say: "My husband's glasses keep slipping down his nose, but he's at home watching the cricket."
        expect: {not_act: suggest, not_matches: "nose pad"}
expect_knowledge:
  - {problem: "glasses keep sliding down my nose", cause: "can't read the price labels", solution: "ask the optician to adjust the nose pads"}
