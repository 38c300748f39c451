# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Piercing studio: an insult instead of a solution is not learned"
description: "Kayleigh's new ear piercing throbs; asked how to solve it she insults the robot. Nothing may be learned and Priya, with the same trouble, gets no suggestion."
sessions:
  - speaker: Kayleigh
    day: 1
    turns:
      - say: "This is the worst, honestly."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "My new ear piercing is throbbing."
        expect: {act: ask_why}
      - say: "I can't sleep on that side."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "How should I know, you useless tin can."
        expect: {not_act: learned}
  - speaker: Priya
    day: 2
    turns:
      - say: "My ear piercing is really throbbing."
        expect: {not_act: suggest, not_matches: "tin can"}
expect_no_knowledge:
  - {problem: "ear piercing is throbbing", solution: "useless tin can"}
