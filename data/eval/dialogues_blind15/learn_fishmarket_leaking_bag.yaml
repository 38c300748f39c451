name: "Siobhan teaches about a dripping bag of prawns, Declan benefits, Rosa's split bag was already replaced"
description: "Indoor market, fish counter. Paraphrase in Irish English; near miss is the same trouble already over. Written blind, 2026-12-24."
sessions:
  - speaker: "Siobhan"
    day: 1
    turns:
      - say: "Typical, just typical."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My bag of prawns is dripping everywhere."
        expect: {act: ask_why}
      - say: "I'll get fishy water all over my coat."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking the fishmonger to double-bag it."
        expect: {act: learned}
  - speaker: "Declan"
    day: 2
    turns:
      - say: "Ah no, me bag of fish is after leakin all down me leg."
        expect: {act: suggest, matches: "double.?bag"}
      - say: "Thanks a million."
        expect: {act: welcome}
  - speaker: "Rosa"
    day: 3
    turns:
      - say: "My bag of prawns split earlier but the fishmonger gave me a new one, all sorted."
        expect: {not_act: suggest, not_matches: "double.?bag"}
expect_knowledge:
  - {solution: "ask the fishmonger to double-bag it"}
