name: Nothing to learn - a cheerful visitor whose words only sound like problems
sessions:
  - speaker: Kirsty
    turns:
      - say: Hiya!
        expect: {act: chat, not_act: [ask_why, suggest]}
      - say: I'm dying to see the new Marvel film.
        expect: {not_act: [ask_why, ask_solvable, ask_solution, learned, suggest, sympathize]}
      - say: The sale in Next is crazy good by the way.
        expect: {not_act: [ask_why, ask_solvable, ask_solution, learned, suggest, sympathize]}
      - say: "No worries, I've got loads of time."
        expect: {not_act: [ask_why, ask_solvable, ask_solution, learned, suggest, sympathize]}
      - say: Right, see ya!
        expect: {act: goodbye}
  - speaker: Kirsty
    day: 2
    turns:
      - say: I'm dying to see that film again.
        expect: {not_act: [suggest, ask_why]}
