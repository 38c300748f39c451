name: "Pauline teaches about a massage chair that is too rough, Gerry benefits, Anita's chair won't start"
description: "Massage chairs. Paraphrase in Glaswegian; near miss is a chair that will not start. Written blind, 2026-12-24."
sessions:
  - speaker: "Pauline"
    day: 1
    turns:
      - say: "Oh, this is a right pain."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The massage chair is too rough on my back."
        expect: {act: ask_why}
      - say: "I'll end up with bruises."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By turning the intensity down to one."
        expect: {act: learned}
  - speaker: "Gerry"
    day: 2
    turns:
      - say: "That massage chair's batterin ma back somethin rotten."
        expect: {act: suggest, matches: "intensity"}
      - say: "Cheers, pal."
        expect: {act: welcome}
  - speaker: "Anita"
    day: 3
    turns:
      - say: "The massage chair won't start, I've put two pound in it."
        expect: {not_act: suggest, not_matches: "intensity"}
expect_knowledge:
  - {solution: "turn the intensity down to one"}
