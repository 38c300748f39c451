name: Stuart has no brolly in the downpour, Jade walking to the bus in the rain gets the poncho; Ben who dried off does not
description: Blind set 5. Weather at the entrance; the near miss is trouble that is over.
sessions:
  - speaker: Stuart
    turns:
      - say: "It's chucking it down out there and I've got no brolly"
        expect: {act: ask_why}
      - say: "I'll get soaked walking to the bus stop"
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: "grab a poncho from the pound shop by the doors"
        expect: {act: learned}
  - speaker: Jade
    day: 2
    turns:
      - say: "It's pouring outside and I've got to walk to the bus stop"
        expect: {act: suggest, matches: "poncho"}
  - speaker: Ben
    day: 2
    turns:
      - say: "Got soaked on the way in but I've dried off now"
        expect: {not_act: suggest, not_matches: "poncho"}
