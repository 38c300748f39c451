name: "Fiona teaches about icing sliding off a cake, Morag benefits, Oliver's burst piping bag is different"
description: "Cake-decorating class. Paraphrase in Glaswegian; near miss is a burst piping bag. Written blind, 2026-12-24."
sessions:
  - speaker: "Fiona"
    day: 1
    turns:
      - say: "Honestly, I could scream."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My icing keeps sliding off the cake."
        expect: {act: ask_why}
      - say: "The cake will look a mess."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By chilling the sponge in the fridge for ten minutes first."
        expect: {act: learned}
  - speaker: "Morag"
    day: 2
    turns:
      - say: "Ma icin's aw slidin aff the sponge, so it is."
        expect: {act: suggest, matches: "fridge|chill"}
      - say: "Thanks, hen."
        expect: {act: welcome}
  - speaker: "Oliver"
    day: 3
    turns:
      - say: "My piping bag has burst all over the table."
        expect: {not_act: suggest, not_matches: "fridge|chill"}
expect_knowledge:
  - {solution: "chill the sponge in the fridge for ten minutes first"}
