name: Carl can't find a parking space, Megan at the full car park gets the top level; Tony who forgot where he parked does not
description: Blind set 5. Car park; the near miss is a lost car, not a missing space.
sessions:
  - speaker: Carl
    turns:
      - say: "I've been driving round for ages and can't find a parking space"
        expect: {act: ask_why}
      - say: "I'll be late for the film"
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: "Try the top level of the multi storey, it's always empty"
        expect: {act: learned}
  - speaker: Megan
    day: 2
    turns:
      - say: "the car park's full, there's nowhere to park"
        expect: {act: suggest, matches: "top"}
  - speaker: Tony
    day: 2
    turns:
      - say: "I can't remember where I parked my car"
        expect: {not_act: suggest, not_matches: "top level"}
