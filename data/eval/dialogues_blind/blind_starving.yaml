name: Starving, taught with a fragment answer; the second visitor is famished
sessions:
  - speaker: Ollie
    turns:
      - say: I'm absolutely starving.
        expect: {act: ask_why}
      - say: get grumpy lol
        expect: {act: ask_solvable}
      - say: "yh"
        expect: {act: ask_solution}
      - say: Grab something to eat at the food court.
        expect: {act: learned}
  - speaker: Beth
    day: 2
    turns:
      - say: I'm famished.
        expect: {act: suggest, matches: "food court|eat"}
      - say: Good shout, thanks.
        expect: {act: welcome}
  - speaker: Sam
    day: 2
    turns:
      - say: My phone screen is cracked.
        expect: {not_act: suggest, not_matches: "food court"}
