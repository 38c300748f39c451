name: Nothing to learn - "dying to see" a film and a film "killing it" are not problems
sessions:
  - speaker: Jess
    turns:
      - say: "I'm dying to see the new Bond film!"
        expect: {not_act: [ask_why, ask_solvable, ask_solution, learned, suggest]}
      - say: "What time's it on?"
        expect: {not_act: [ask_solvable, ask_solution, learned, suggest]}
      - say: "Ta, bye!"
        expect: {act: [goodbye, welcome], not_act: [learned, suggest]}
  - speaker: Omar
    day: 2
    turns:
      - say: "That new film is killing it at the box office."
        expect: {not_act: [ask_why, ask_solvable, ask_solution, learned, suggest]}
      - say: "I'm dying to see it too tbh"
        expect: {not_act: [ask_why, ask_solvable, ask_solution, learned, suggest]}
expect_no_knowledge:
  - {problem: "dying to see the film"}
  - {problem: "the film is killing it"}
