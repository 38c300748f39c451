name: Ollie has hiccups but no idea how to stop them; nothing is learned and Zara gets no suggestion
description: Blind set 5. "No idea" is not a solution.
sessions:
  - speaker: Ollie
    turns:
      - say: "I've got hiccups and they won't go away"
        expect: {act: ask_why}
      - say: "it's so embarrassing, and it hurts my chest a bit"
        expect: {act: ask_solvable}
      - say: "yes probably"
        expect: {act: ask_solution}
      - say: "no idea mate, never found anything that works"
        expect: {not_act: learned}
  - speaker: Zara
    day: 2
    turns:
      - say: "I can't get rid of these hiccups"
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: no idea}
