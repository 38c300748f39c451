name: Tariq loses his car keys, then finds them in his pocket; nothing is learned
sessions:
  - speaker: Tariq
    turns:
      - say: Oh no, I've lost my car keys.
        expect: {act: ask_why}
      - say: Oh wait, hang on... no, they're in my coat pocket. Never mind!
        expect: {not_act: [ask_solvable, ask_solution, learned, suggest]}
      - say: Sorry about that, bye.
        expect: {act: goodbye}
  - speaker: Lucy
    day: 2
    turns:
      - say: I can't find my keys.
        expect: {not_act: suggest}
expect_no_knowledge:
  - {problem: "I've lost my car keys"}
  - {cause: "they're in my coat pocket"}
