name: Karen finds it noisy for her son; Mo finds it really loud
sessions:
  - speaker: Karen
    turns:
      - say: It's so noisy in here.
        expect: {act: ask_why}
      - say: My son is autistic and gets overwhelmed.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Go to the quiet room next to customer services.
        expect: {act: learned}
  - speaker: Mo
    day: 2
    turns:
      - say: It is really loud in here.
        expect: {act: suggest, matches: "quiet room"}
