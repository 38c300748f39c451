name: "Pet grooming salon: Gail teaches that matted fur needs a trim, Priya benefits, Derek's moulting cat gets nothing"
description: >
  Written blind (see README.md). Day 1 Gail teaches problem, consequence and
  solution; day 2 Priya describes the same trouble in her own words; day 3
  Derek has a different fur problem (shedding, not matting).
sessions:
  - speaker: Gail
    day: 1
    turns:
      - say: "Honestly, this is doing my head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My dog's fur is all matted."
        expect: {act: ask_why}
      - say: "It will hurt her when I brush it."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By booking her in for a short trim at the grooming salon."
        expect: {act: learned}
  - speaker: Priya
    day: 2
    turns:
      - say: "Look at my poor spaniel, his coat's gone into horrible tangled clumps."
        expect: {act: suggest, matches: "trim"}
      - say: "Oh, thank you!"
        expect: {act: welcome}
  - speaker: Derek
    day: 3
    turns:
      - say: "My cat's moulting all over the back seat of my car."
        expect: {not_act: suggest}
