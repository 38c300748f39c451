name: "Bowling alley: Wayne teaches bumpers for gutter balls, Aisha benefits, Kev's jammed ball return gets nothing"
description: >
  Written blind (see README.md). Day 3 is a different lane problem.
sessions:
  - speaker: Wayne
    day: 1
    turns:
      - say: "Oh, for crying out loud."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My little lad keeps bowling it straight in the gutter."
        expect: {act: ask_why}
      - say: "He'll get upset and want to go home."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Just ask the desk to put the bumpers up on your lane."
        expect: {act: learned}
  - speaker: Aisha
    day: 2
    turns:
      - say: "Every ball my daughter rolls ends up in the side channel and she's nearly in tears."
        expect: {act: suggest, matches: "bumper"}
      - say: "Thank you, that's brilliant."
        expect: {act: welcome}
  - speaker: Kev
    day: 3
    turns:
      - say: "The ball return on lane six has jammed and our balls aren't coming back."
        expect: {not_act: suggest}
