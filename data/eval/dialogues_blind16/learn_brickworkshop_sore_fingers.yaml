name: "blind16: Mrs Okafor teaches the brick separator for sore fingers at the brick workshop, Tom benefits, Jade's missing instructions are different"
description: >
  Brick-toy store workshop. Day 1 Mrs Okafor (Nigerian English) says her fingers are sore from
  pulling bricks apart, so she cannot finish the model with her son, and that the orange brick
  separator helps. Day 2 Tom says the same in his own words. Day 3 Jade cannot find the
  instructions, which a separator does not fix.
sessions:
  - speaker: Mrs Okafor
    day: 1
    turns:
      - say: "Haba, this thing is so annoying o."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My fingers are sore from pulling the bricks apart."
        expect: {act: ask_why}
      - say: "I cannot finish the model with my son."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the orange brick separator from the tray."
        expect: {act: learned}
  - speaker: Tom
    day: 2
    turns:
      - say: "Prising these bricks apart has made my fingers really sore."
        expect: {act: suggest, matches: "separator"}
      - say: "Thank you!"
        expect: {act: welcome}
  - speaker: Jade
    day: 3
    turns:
      - say: "I can't find the instructions for the spaceship set anywhere."
        expect: {not_act: suggest, not_matches: "separator"}
expect_knowledge:
  - {solution: "using the orange brick separator from the tray"}
