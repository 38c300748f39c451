name: "Click-and-collect point: heavy shopping and a trolley"
description: >-
  Blind9 learning suite. Maureen teaches problem, cause and solution on day 1 in the order of
  the background's example; Gordon states the same problem in other words on day 2 and must get
  the suggestion; Sue has a near miss on day 3 and must not.
sessions:
  - speaker: Maureen
    day: 1
    turns:
      - say: "it is so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "My shopping bags are too heavy."
        expect: {act: ask_why}
      - say: "I'll hurt my back carrying them to the car"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By borrowing a trolley from the click and collect point."
        expect: {act: learned}
  - speaker: Gordon
    day: 2
    turns:
      - say: "i cant lug all this lot to the car, it weighs a ton"
        expect: {act: suggest, matches: "trolley"}
      - say: "good shout, thanks"
        expect: {act: welcome}
  - speaker: Sue
    day: 3
    turns:
      - say: "my bag for life's just ripped at the handle"
        expect: {not_act: suggest}
