name: Jamal spills coffee on his shirt; Ellie spills her latte on her top
sessions:
  - speaker: Jamal
    turns:
      - say: Oh no, I spilt coffee on my shirt.
        expect: {act: ask_why}
      - say: I have a job interview in an hour.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Get it cleaned at the dry cleaner's on the ground floor.
        expect: {act: learned}
  - speaker: Ellie
    day: 2
    turns:
      - say: Ugh, I've spilled my latte all over my top.
        expect: {act: suggest, matches: "clean"}
