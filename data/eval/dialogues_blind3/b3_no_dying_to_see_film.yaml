name: Kai is excited and chatty; nothing is a problem, nothing is learned
sessions:
  - speaker: Kai
    turns:
      - say: Hiya!
        expect: {act: chat, not_act: [ask_why, suggest]}
      - say: I'm dying to see the new Pixar film.
        expect: {not_act: [ask_why, ask_solvable, learned, suggest]}
      - say: The sale in the sports shop is crazy good btw
        expect: {not_act: [ask_why, ask_solvable, learned, suggest]}
      - say: What time does the cinema open?
        expect: {not_act: [ask_why, learned, suggest]}
      - say: Cheers, bye!
        expect: {act: goodbye, not_act: [ask_why, learned]}
expect_no_knowledge:
  - {problem: dying to see the film}
  - {problem: the sale is crazy good}
