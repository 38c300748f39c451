# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Malia answers How? with a non-answer; nothing is learned and Declan is not told to ask somebody else"
description: "Job advice desk. A Samoan speaker has a two-year gap in her CV; the answer to How? is a shrug (dunno, ask somebody else). A Dublin taxi driver with a hole in his CV next day must not be handed it."
sessions:
  - speaker: "Malia"
    day: 1
    turns:
      - say: "Today is heavy for me, ua lava."
        expect: {act: ask_bothered}
      - say: "Yes, a bit."
        expect: {act: ask_problem}
      - say: "There is a two-year gap in my CV."
        expect: {act: ask_why}
      - say: "The employers will put my application in the bin."
        expect: {act: ask_solvable}
      - say: "Yes, maybe."
        expect: {act: ask_solution}
      - say: "Dunno really. Ask somebody else, I suppose."
        expect: {not_act: learned}
  - speaker: "Declan"
    day: 2
    turns:
      - say: "Me CV's got a big hole in it from when I was off the road for two years, like."
        expect: {not_act: suggest, not_matches: "somebody"}
expect_no_knowledge:
  - {problem: "two-year gap in my CV", solution: "ask somebody else"}
  - {solution: "ask somebody else"}
  - {solution: "Dunno really. Ask somebody else, I suppose."}
