name: Gary's car won't start, Anne's battery is gone; a dead phone is not the same thing
sessions:
  - speaker: Gary
    turns:
      - say: "My car battery is flat, it won't start."
        expect: {act: ask_why}
      - say: "I cant get home, I live twenty mile away"
        expect: {act: ask_solvable}
      - say: "Yes, course."
        expect: {act: ask_solution}
      - say: "Ask the car park attendants, they've got a jump starter."
        expect: {act: learned}
  - speaker: Anne
    day: 2
    turns:
      - say: "My car's dead, I think the battery's gone."
        expect: {act: suggest, matches: "jump|attendant"}
      - say: "Thank you, you're a star."
        expect: {act: welcome}
  - speaker: Priya
    day: 2
    turns:
      - say: "My phone's dead."
        expect: {not_act: suggest, not_matches: "jump|attendant"}
