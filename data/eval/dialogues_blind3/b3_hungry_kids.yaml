name: Paul's kids are starving; Grace's children are really hungry; a thirsty man gets no snack
sessions:
  - speaker: Paul
    turns:
      - say: The kids are starving.
        expect: {act: ask_why}
      - say: They get grumpy and start crying.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Get them something from the snack stand by the fountain.
        expect: {act: learned}
  - speaker: Grace
    day: 2
    turns:
      - say: My children are really hungry.
        expect: {act: suggest, matches: "snack"}
  - speaker: Ian
    day: 3
    turns:
      - say: I'm really thirsty.
        expect: {not_act: suggest, not_matches: "snack"}
