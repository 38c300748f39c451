name: "blind16: Colin teaches wax paper and a tub for blue cheese stinking out a bag, Nkechi benefits, Rhys's sold-out cheese is different"
description: >
  Cheese shop. Day 1 Colin says his blue cheese is making his bag stink, all his other shopping
  will smell of it, and wrapping it in wax paper in a tub helps. Day 2 Nkechi says the stilton is
  stinking out her shopping bag. Day 3 Rhys's cheese is sold out, which wrapping does not fix.
sessions:
  - speaker: Colin
    day: 1
    turns:
      - say: "Blimey, this is a nightmare."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "This blue cheese is making my bag stink."
        expect: {act: ask_why}
      - say: "All my other shopping will smell of it."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wrapping it in wax paper and putting it in a tub."
        expect: {act: learned}
  - speaker: Nkechi
    day: 2
    turns:
      - say: "The stilton I bought is stinking out my whole shopping bag."
        expect: {act: suggest, matches: "wax"}
      - say: "Ah, thank you."
        expect: {act: welcome}
  - speaker: Rhys
    day: 3
    turns:
      - say: "The cheese I came in for is sold out."
        expect: {not_act: suggest, not_matches: "wax"}
expect_knowledge:
  - {solution: "wrapping it in wax paper and putting it in a tub"}
