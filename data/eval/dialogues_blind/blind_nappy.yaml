name: A baby with a dirty nappy; an American parent says "diaper"
sessions:
  - speaker: Laura
    turns:
      - say: Ugh, the baby's got a dirty nappy.
        expect: {act: ask_why}
      - say: She'll get nappy rash.
        expect: {act: ask_solvable}
      - say: "Of course"
        expect: {act: ask_solution}
      - say: Change her in the baby changing room by the toilets.
        expect: {act: learned}
  - speaker: Jenna
    day: 2
    turns:
      - say: My little one needs a diaper change.
        expect: {act: suggest, matches: "changing room"}
      - say: Thank you!
        expect: {act: welcome}
