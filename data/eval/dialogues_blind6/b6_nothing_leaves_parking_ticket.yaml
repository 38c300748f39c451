name: Rob leaves before saying how to solve a swallowed parking ticket; Sue, with the same trouble, gets no suggestion
description: Blind set 6. The teacher goes midway, and his goodbye ("there's my lift") is not a solution.
sessions:
  - speaker: Rob
    turns:
      - say: "The pay machine's swallowed my parking ticket"
        expect: {act: ask_why}
      - say: "I can't get out of the car park without it"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "oh there's my lift, gotta dash, bye!"
        expect: {not_act: learned}
  - speaker: Sue
    day: 2
    turns:
      - say: "the machine's eaten my car park ticket"
        expect: {not_act: suggest, not_matches: "lift|dash"}
