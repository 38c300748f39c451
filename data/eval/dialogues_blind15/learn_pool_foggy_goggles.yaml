name: "Aaron teaches about fogging goggles, Shauna benefits, Tomasz's leaking goggles are different"
description: "Mall swimming pool. Paraphrase in Geordie; near miss by a learner of English: leaking goggles, not fogging. Written blind, 2026-12-24."
sessions:
  - speaker: "Aaron"
    day: 1
    turns:
      - say: "Honestly, this is doing my head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My goggles keep fogging up."
        expect: {act: ask_why}
      - say: "I can't see where I'm swimming."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By rubbing a drop of baby shampoo on the lenses."
        expect: {act: learned}
  - speaker: "Shauna"
    day: 2
    turns:
      - say: "Me goggles are steamin up, man, I cannot see owt."
        expect: {act: suggest, matches: "shampoo"}
      - say: "Cheers, pet."
        expect: {act: welcome}
  - speaker: "Tomasz"
    day: 3
    turns:
      - say: "My goggles is leaking, the water come in my eyes."
        expect: {not_act: suggest, not_matches: "shampoo"}
expect_knowledge:
  - {solution: "rub a drop of baby shampoo on the lenses"}
