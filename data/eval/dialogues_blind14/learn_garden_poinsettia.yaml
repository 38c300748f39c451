name: "blind14 garden centre in winter: a wilting poinsettia, wrap it in paper"
description: >-
  Written blind on 2026-12-24. Jenny, at the mall garden centre, teaches that a
  wilting poinsettia will be dead before Christmas, and that you wrap it in paper
  before taking it outside. On day 2 Tomasz, a Polish speaker with little English,
  says his poinsettia's leaves are drooping and must be offered the wrapping. On day 3
  Pat's Christmas tree is dropping needles, which sounds alike but is a different
  problem, and must not get the wrapping.
sessions:
  - speaker: Jenny
    day: 1
    turns:
      - say: "Oh, for goodness' sake."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The poinsettia I bought is wilting."
        expect: {act: ask_why}
      - say: "It will be dead before Christmas."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wrapping it in paper before you take it outside."
        expect: {act: learned}
  - speaker: Tomasz
    day: 2
    turns:
      - say: "Please, my poinsettia, the leaves all going down, very sad."
        expect: {act: suggest, matches: "wrap|paper"}
      - say: "Thank you."
        expect: {act: welcome}
  - speaker: Pat
    day: 3
    turns:
      - say: "My Christmas tree's dropping needles all over the carpet."
        expect: {not_act: suggest, not_matches: "wrap"}
expect_knowledge:
  - {solution: "wrap it in paper before you take it outside"}
