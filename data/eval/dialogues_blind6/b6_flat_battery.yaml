name: Gary's car battery is flat, Sandra gets the jump-starter tip; Tom's flat tyre does not
description: Blind set 6. A car problem in the car park; the near miss shares the word "flat".
sessions:
  - speaker: Gary
    turns:
      - say: "Car won't start, the battery's flat"
        expect: {act: ask_why}
      - say: "well I can't get home can I"
        expect: {act: ask_solvable}
      - say: "Yep"
        expect: {act: ask_solution}
      - say: "ask at the car park office, they've got a jump starter you can borrow"
        expect: {act: learned}
  - speaker: Sandra
    day: 2
    turns:
      - say: "I think the battery's died on my car, it won't start"
        expect: {act: suggest, matches: "jump"}
      - say: "Thank you!"
        expect: {act: welcome}
  - speaker: Tom
    day: 2
    turns:
      - say: "I've got a flat tyre on the car"
        expect: {not_act: suggest, not_matches: "jump"}
