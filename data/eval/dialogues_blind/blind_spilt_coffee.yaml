name: Coffee spilled on a shirt; the second visitor spilt tea on a top
sessions:
  - speaker: Ruth
    turns:
      - say: Oops, I spilled coffee all over my shirt.
        expect: {act: ask_why}
      - say: It'll stain.
        expect: {act: ask_solvable}
      - say: "Hopefully yes"
        expect: {act: ask_solution}
      - say: Rinse it with cold water straight away.
        expect: {act: learned}
  - speaker: Jamal
    day: 2
    turns:
      - say: Damn, I just spilt tea down my top.
        expect: {act: suggest, matches: "cold water"}
      - say: Cheers
        expect: {act: welcome}
