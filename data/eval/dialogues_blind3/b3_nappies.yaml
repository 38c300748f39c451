name: Jess has run out of nappies; Mark has none left either
sessions:
  - speaker: Jess
    turns:
      - say: I've run out of nappies.
        expect: {act: ask_why}
      - say: The baby will get a rash if she stays in a wet one.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Buy some at the chemist on level one.
        expect: {act: learned}
  - speaker: Mark
    day: 3
    turns:
      - say: We haven't got any nappies left for our little one.
        expect: {act: suggest, matches: "chemist"}
