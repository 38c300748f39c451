name: "blind16: Aidan teaches asking for a lighter roast for bitter coffee, Wei Ling benefits, Pat's cold coffee is different"
description: >
  Coffee roastery. Day 1 Aidan says his coffee is too bitter, he cannot drink it, and asking for a
  lighter roast helps. Day 2 Wei Ling (Singlish) says the coffee is so bitter she cannot stand it.
  Day 3 Pat's coffee has gone cold, which a lighter roast does not fix.
sessions:
  - speaker: Aidan
    day: 1
    turns:
      - say: "Ugh, that's grim."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My coffee is too bitter."
        expect: {act: ask_why}
      - say: "I can't drink it."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking for a lighter roast."
        expect: {act: learned}
  - speaker: Wei Ling
    day: 2
    turns:
      - say: "This coffee so bitter one, cannot tahan."
        expect: {act: suggest, matches: "lighter"}
      - say: "Thanks ah."
        expect: {act: welcome}
  - speaker: Pat
    day: 3
    turns:
      - say: "My coffee has gone stone cold while I was chatting."
        expect: {not_act: suggest, not_matches: "lighter"}
expect_knowledge:
  - {solution: "asking for a lighter roast"}
