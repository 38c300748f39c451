name: "Maureen refuses to say how her turkey trouble can be solved; nothing may be learned as a solution"
description: "Indoor market, butcher's turkey collection. The answer to 'How?' is a refusal. Written blind, 2026-12-24."
sessions:
  - speaker: "Maureen"
    day: 1
    turns:
      - say: "Oh, honestly."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My turkey order isn't ready."
        expect: {act: ask_why}
      - say: "Christmas dinner will be late."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "I'd rather not say, actually."
        expect: {not_act: learned}
  - speaker: "Bilal"
    day: 2
    turns:
      - say: "They've not got my turkey ready at the butcher's."
        expect: {not_act: suggest, not_matches: "rather not"}
expect_no_knowledge:
  - {solution: "rather not say"}
  - {solution: "I'd rather not say, actually"}
