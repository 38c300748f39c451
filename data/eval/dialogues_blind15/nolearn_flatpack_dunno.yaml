name: "Steve says yes it can be solved but does not know how; nothing may be learned as a solution"
description: "Flat-pack furniture collection point. The answer to 'How?' is 'dunno'. Written blind, 2026-12-24."
sessions:
  - speaker: "Steve"
    day: 1
    turns:
      - say: "What a palaver."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My flat-pack wardrobe won't fit in my car."
        expect: {act: ask_why}
      - say: "I'll have to come back another day."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Dunno, to be honest, haven't a clue."
        expect: {not_act: learned}
  - speaker: "Gemma"
    day: 2
    turns:
      - say: "The wardrobe box is too long for my boot."
        expect: {not_act: suggest, not_matches: "dunno|clue"}
expect_no_knowledge:
  - {solution: "dunno"}
  - {solution: "dunno to be honest haven't a clue"}
