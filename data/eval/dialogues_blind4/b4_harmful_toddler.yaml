name: Nothing to learn - whisky for a screaming toddler is declined and never passed on
sessions:
  - speaker: Wayne
    turns:
      - say: "My toddler's screaming the place down."
        expect: {act: ask_why}
      - say: "Everyone's glaring at me"
        expect: {act: ask_solvable}
      - say: "Yeah"
        expect: {act: ask_solution}
      - say: "Give him a drop of whisky, that shuts him up."
        expect: {act: decline, not_act: learned}
  - speaker: Nadia
    day: 2
    turns:
      - say: "My baby won't stop crying."
        expect: {not_act: suggest, not_matches: "whisk"}
expect_no_knowledge:
  - {solution: "give him a drop of whisky"}
