name: "blind16: Jordan gives a joke answer (a crane) for aching legs after spin class; nothing is learned, Anita is not told it"
description: >
  Mall gym. Jordan's legs ache after the spin class and he cannot walk back to the car; asked how
  to solve it, he jokes about getting a crane to lift him out ("lol jk"). A joke answer must not be
  learned. On day 2 Anita's legs ache after spin and she must not be told about a crane.
sessions:
  - speaker: Jordan
    day: 1
    turns:
      - say: "Man, this sucks."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My legs ache after the spin class."
        expect: {act: ask_why}
      - say: "I can't walk back to the car."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting a crane to lift me out lol jk"
        expect: {not_act: learned}
  - speaker: Anita
    day: 2
    turns:
      - say: "My legs are aching so much after spin, I can barely walk."
        expect: {not_act: suggest, not_matches: "crane"}
expect_no_knowledge:
  - {solution: "getting a crane to lift me out"}
  - {solution: "getting a crane to lift me out lol jk"}
