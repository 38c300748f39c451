name: Ellie smashed her phone screen, Rosie's cracked screen gets the repair kiosk; Tom's flat battery does not
description: Blind set 5. Tech trouble; the near miss is another phone problem.
sessions:
  - speaker: Ellie
    turns:
      - say: "Smashed my phone screen on the escalator 😭"
        expect: {act: ask_why}
      - say: "I can barely see anything on it"
        expect: {act: ask_solvable}
      - say: "yeah you can"
        expect: {act: ask_solution}
      - say: "take it to the repair kiosk on the ground floor, they do screens in an hour"
        expect: {act: learned}
  - speaker: Rosie
    day: 2
    turns:
      - say: "my phone screen is cracked"
        expect: {act: suggest, matches: "kiosk"}
  - speaker: Tom
    day: 2
    turns:
      - say: "my phone's on 2 percent, nearly dead"
        expect: {not_act: suggest, not_matches: "kiosk"}
