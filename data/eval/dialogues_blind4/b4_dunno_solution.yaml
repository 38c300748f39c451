name: Nothing to learn - Ivy has no idea how to stop her ice cream melting
sessions:
  - speaker: Ivy
    turns:
      - say: "My ice cream is melting everywhere."
        expect: {act: ask_why}
      - say: "it's dripping all down my hand, so sticky"
        expect: {act: ask_solvable}
      - say: "I suppose so"
        expect: {act: ask_solution}
      - say: "Hmm, I dunno really."
        expect: {not_act: [learned, suggest]}
  - speaker: Sol
    day: 2
    turns:
      - say: "My ice cream's melting all over me."
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: "I dunno"}
