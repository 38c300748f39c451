name: When unsure, the robot asks whether it is a problem and learns from the answer
sessions:
  - speaker: Ada
    turns:
      - say: I left my umbrella on the bus.
        expect: {act: ask_bothered, text: "Is that a problem for you?"}
      - say: "Yes."
        expect: {act: ask_why, matches: "why leaving your umbrella is a problem"}
      - say: I will get wet.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Ask at the lost property office.
        expect: {act: learned}
  - speaker: Ben
    day: 2
    turns:
      - say: I left my umbrella on the bus.
        expect: {act: suggest, solution: ask at the lost property office}
