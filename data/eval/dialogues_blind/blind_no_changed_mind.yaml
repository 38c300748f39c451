name: Nothing to learn - the visitor takes the complaint back
sessions:
  - speaker: Fiona
    turns:
      - say: It's freezing in here.
        expect: {act: ask_why}
      - say: Actually no, forget it, I'm fine now.
        expect: {not_act: [ask_solvable, ask_solution, learned]}
  - speaker: Callum
    day: 2
    turns:
      - say: I'm so cold.
        expect: {not_act: suggest}
