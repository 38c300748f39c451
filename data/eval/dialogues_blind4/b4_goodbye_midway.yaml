name: Nothing to learn - Harry's bus comes before he says how to solve it
sessions:
  - speaker: Harry
    turns:
      - say: "I've lost one of my gloves."
        expect: {act: ask_why}
      - say: "My hands'll freeze on the walk home."
        expect: {act: ask_solvable}
      - say: "Oh sorry, that's my bus, gotta go. Bye!"
        expect: {act: goodbye, not_act: [learned, ask_solution]}
  - speaker: Mia
    day: 2
    turns:
      - say: "I can't find my glove anywhere."
        expect: {not_act: suggest}
