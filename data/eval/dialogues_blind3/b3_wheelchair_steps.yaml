name: Rob cannot get his wheelchair up the steps; Fatima cannot get hers up the stairs
sessions:
  - speaker: Rob
    turns:
      - say: My wheelchair can't get up the steps at the cinema entrance.
        expect: {act: ask_why}
      - say: I will miss the start of the film.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Use the ramp round the side.
        expect: {act: learned}
  - speaker: Fatima
    day: 2
    turns:
      - say: I can't get my wheelchair up these stairs.
        expect: {act: suggest, matches: "ramp"}
