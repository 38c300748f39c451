name: Amy's new shoes give her blisters; Zoe has a blister from her shoes
sessions:
  - speaker: Amy
    turns:
      - say: My new shoes are giving me blisters.
        expect: {act: ask_why}
      - say: it hurts to walk
        expect: {act: ask_solvable}
      - say: "Yep."
        expect: {act: ask_solution}
      - say: Get some plasters from the pharmacy.
        expect: {act: learned}
  - speaker: Zoe
    day: 2
    turns:
      - say: I've got a blister from these shoes.
        expect: {act: suggest, matches: "plaster"}
