name: Bethan (Welsh) teaches gloves for frozen hands at the Christmas market; Kwame gets it, Ffion (sticky hands) does not
description: >
  Written blind (see README.md). Day 1 Bethan teaches: my hands are frozen stiff -> my
  fingers will go numb -> wear gloves. Day 2 Kwame can't feel his fingers by the stalls.
  Day 3 Ffion's hands are sticky from churros: hands again, but not cold.
sessions:
  - speaker: Bethan
    turns:
      - say: "Duw, this is miserable."
        expect: {act: ask_bothered}
      - say: "Yes, love."
        expect: {act: ask_problem}
      - say: "My hands are frozen stiff."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "My fingers will go numb."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wearing gloves."
        expect: {act: learned}
  - speaker: Kwame
    day: 2
    turns:
      - say: "I can't feel my fingers, it's bitter out here by these stalls."
        expect: {act: suggest, matches: "glove"}
      - say: "Thank you, I will."
        expect: {act: welcome}
  - speaker: Ffion
    day: 3
    turns:
      - say: "My hands are all sticky from the churros."
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: wear gloves}
