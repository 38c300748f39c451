name: Nothing to learn - the lost umbrella turns up halfway through
sessions:
  - speaker: Agnes
    turns:
      - say: I can't find my umbrella.
        expect: {act: ask_why}
      - say: I'll get wet going home.
        expect: {act: ask_solvable}
      - say: Oh wait, it's in my bag. Never mind!
        expect: {not_act: [ask_solution, learned]}
  - speaker: Nick
    day: 2
    turns:
      - say: I've lost my umbrella.
        expect: {not_act: suggest}
