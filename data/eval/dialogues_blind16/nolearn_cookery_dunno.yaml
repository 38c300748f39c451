name: "blind16: Helen says she doesn't know how to fix sticky dough at the kids' cookery class; no solution is learned, Sam is not told 'dunno'"
description: >
  Kids' cookery class. Helen's dough is too sticky and sticks to the table; she says it can be
  solved but then does not know how. "Dunno" is not a solution and must not be stored as one. On
  day 2 Sam (a child) has sticky dough and must not be given a suggestion.
sessions:
  - speaker: Helen
    day: 1
    turns:
      - say: "Oh, this is such a faff."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The dough is too sticky."
        expect: {act: ask_why}
      - say: "It sticks to the table."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Dunno, no idea really."
        expect: {not_act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: "my dough is all sticky and gloopy"
        expect: {not_act: suggest, not_matches: "dunno|no idea"}
expect_no_knowledge:
  - {solution: "dunno"}
  - {solution: "no idea"}
  - {solution: "dunno, no idea really"}
